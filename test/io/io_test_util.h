#pragma once

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/simulation/ray_caster.h>

namespace polarscan_io_test {

/** \brief A fresh path in the temp dir named after the running test; the file is removed on destruction. */
class TempFile {
 public:
  explicit TempFile(const std::string& suffix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::string(::testing::TempDir()) + "polarscan_io_" + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()) + suffix;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  /** \brief Writes `content` to the file (binary). */
  void write(const std::string& content) const { std::ofstream(path_, std::ios::binary) << content; }

 private:
  std::string path_;
};

/** \brief A ray-cast scan in a 7 m x 5 m room; beams past range_max are NaN. */
inline polarscan::PolarScan roomScan(std::size_t beams = 181, double fov = M_PI, double range_max = 4.0) {
  polarscan::simulation::Scene room;
  room.walls = {{{-3, -2}, {4, -2}}, {{4, -2}, {4, 3}}, {{4, 3}, {-3, 3}}, {{-3, 3}, {-3, -2}}};
  polarscan::simulation::RangeSensor sensor;
  sensor.geometry = polarscan::ScanGeometry::centered(beams, fov);
  sensor.range_max = range_max;
  return polarscan::simulation::castScan(room, {0.3, 0.2, 0.1}, sensor);
}

/** \brief Shared data dir, or "" (then the caller skips). */
inline std::string sharedData(const std::string& relative) {
  const std::string path = std::string(POLARSCAN_SHARED_DATA_DIR) + "/" + relative;
  return std::ifstream(path).good() ? path : std::string();
}

}  // namespace polarscan_io_test
