// A log's saturation reading found from the data (issue 17, cause 0): the cluster at the top of the range,
// or a stated PARAM maximum, mapped to no return; logs without one keep their far returns.
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/keyframes.h>
#include <polarscan/io/saturation.h>

#include "../shared_data.h"
#include "io_test_util.h"

using namespace polarscan;
using polarscan_io_test::TempFile;

namespace {

constexpr double kDeg = M_PI / 180.0;

/** \brief FLASER lines of a robot driving down a 4 m wide corridor whose ends are out of the scanner's
  * range, which writes `saturation` there: 30 scans of 181 beams, the walls at 2 m +- the robot's sway
  * (to 1 cm, as the logs print), and on beam 90 (straight ahead) a pillar `pillar` [m] away, coming 1 cm
  * closer per scan: a real far return just below the saturation value. Beams within 20 deg of the axis
  * see the corridor's open end. */
std::string corridorLog(float saturation, float pillar) {
  std::ostringstream log;
  for (int k = 0; k < 30; ++k) {
    io::CarmenRecord r;
    r.scan.ranges.resize(181);
    const double sway = 0.05 * std::sin(0.7 * k);
    for (int i = 0; i < 181; ++i) {
      const double b = (i - 90) * kDeg;
      const double wall = (b < 0 ? 2.0 + sway : 2.0 - sway) / std::abs(std::sin(b));
      const bool open = std::abs(b) < 20 * kDeg || wall >= saturation;
      r.scan.ranges[i] = open ? saturation : static_cast<float>(std::round(wall * 100.0) / 100.0);
    }
    r.scan.ranges[90] = pillar - 0.01f * static_cast<float>(k);
    r.scan.angle_min = -M_PI / 2;
    r.scan.angle_increment = kDeg;
    r.laser = r.odom = {0.3 * k, 0.0, 0.0};
    r.timestamp = r.logger_timestamp = 100.0 + 0.2 * k;
    io::writeFlaserLine(log, r);
  }
  return log.str();
}

std::size_t countEqual(const std::vector<float>& ranges, float value) {
  std::size_t n = 0;
  for (float r : ranges) n += r == value;
  return n;
}

}  // namespace

TEST(Saturation, AnUnlistedSaturationValueBecomesNoReturnAndRealFarReturnsStay) {
  // 81.83 is in a Radish log kept aside; 8.19 and 30.0 are maxima of scanners no listed code covers.
  for (const float s : {81.83f, 8.19f, 30.0f}) {
    SCOPED_TRACE(s);
    TempFile file(".clf");
    file.write(corridorLog(s, s - 0.4f));
    io::CarmenLogReader raw(file.path(), [] {
      io::CarmenLogOptions o;
      o.saturation.enabled = false;
      return o;
    }());
    io::CarmenLogReader reader(file.path());
    const io::Saturation& found = reader.saturation();
    EXPECT_EQ(found.source, io::SaturationSource::kCluster) << io::describe(found);
    EXPECT_EQ(found.value, s);
    EXPECT_NE(io::describe(found).find("cluster of " + std::to_string(found.readings) + " readings"), std::string::npos)
        << io::describe(found);
    std::size_t saturated = 0, scans = 0;
    for (io::CarmenRecord a, b; raw.next(a);) {
      ASSERT_TRUE(reader.next(b));
      ++scans;
      saturated += countEqual(a.scan.ranges, s);
      EXPECT_EQ(b.scan.range_max, s);
      for (std::size_t i = 0; i < a.scan.ranges.size(); ++i) {
        if (a.scan.ranges[i] == s)
          EXPECT_TRUE(std::isnan(b.scan.ranges[i])) << "beam " << i;
        else
          EXPECT_EQ(b.scan.ranges[i], a.scan.ranges[i]) << "beam " << i;  // the walls and the pillar stay
      }
    }
    EXPECT_EQ(scans, 30u);
    EXPECT_GT(saturated, 1000u);
    EXPECT_EQ(found.readings, saturated);

    // The keyframe reader (and through it eval --keyframes and slam --keyframes) reads it the same way.
    io::KeyframeReader keyframes(file.path());
    EXPECT_EQ(keyframes.saturation().value, s);
    io::Keyframe k;
    ASSERT_TRUE(keyframes.next(k));
    EXPECT_TRUE(std::isnan(k.scan.scan.ranges[100]));  // 10 deg left of the axis: the open end
    EXPECT_EQ(k.scan.scan.ranges[90], s - 0.4f);
  }
}

TEST(Saturation, ALogWithoutAClusterKeepsEveryFarReturn) {
  // Returns thinning out towards 60 m, as outdoors without a saturation code: the bins near the robot hold
  // more than min_readings, but none stands above the density below it. No reading is lost.
  std::mt19937 random(3);
  std::exponential_distribution<float> far(0.15f);
  std::ostringstream log;
  std::vector<float> written;
  for (int k = 0; k < 200; ++k) {
    io::CarmenRecord r;
    r.scan.ranges.resize(181);
    for (float& x : r.scan.ranges) x = std::round(std::min(1.0f + far(random), 60.0f) * 100.0f) / 100.0f;
    r.scan.angle_min = -M_PI / 2;
    r.scan.angle_increment = kDeg;
    r.timestamp = r.logger_timestamp = k;
    written.insert(written.end(), r.scan.ranges.begin(), r.scan.ranges.end());
    io::writeFlaserLine(log, r);
  }
  TempFile file(".clf");
  file.write(log.str());
  io::CarmenLogReader reader(file.path());
  EXPECT_EQ(reader.saturation().source, io::SaturationSource::kNone) << io::describe(reader.saturation());
  EXPECT_TRUE(std::isinf(reader.saturation().value));
  std::size_t i = 0;
  for (io::CarmenRecord r; reader.next(r);)
    for (float x : r.scan.ranges) EXPECT_EQ(x, written[i++]);
  EXPECT_EQ(i, written.size());
}

TEST(SaturationHistogram, APileThatIsNotASaturationIsNamedAndKept) {
  // One surface seen from one place: a stationary robot's beam through a door reads 7.23 m 500 times
  // while everything else lies within 5 m. A pile, but in one direction.
  io::SaturationHistogram door;
  for (int k = 0; k < 500; ++k) {
    for (int i = 0; i < 181; ++i) door.add(i == 60 ? 7.23f : 1.0f + 0.02f * static_cast<float>(i), (i - 90) * kDeg);
  }
  io::Saturation s = door.find();
  EXPECT_EQ(s.source, io::SaturationSource::kNone);
  EXPECT_NE(s.rejected.find("comes from one direction"), std::string::npos) << s.rejected;
  EXPECT_NE(io::describe(s).find("7.23 m"), std::string::npos) << io::describe(s);

  // A code well inside the range (30 m) with real returns spread above it is not at the top.
  io::SaturationHistogram inside;
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 181; ++i)
      inside.add(i % 3 == 0 ? 30.0f : 31.0f + 0.01f * static_cast<float>((37 * i + 101 * k) % 3000), (i - 90) * kDeg);
  }
  s = inside.find();
  EXPECT_EQ(s.source, io::SaturationSource::kNone);
  EXPECT_NE(s.rejected.find("is not at the top"), std::string::npos) << s.rejected;

  // The same pile with nothing above it is the saturation.
  io::SaturationHistogram top;
  for (int i = 0; i < 181; ++i) top.add(i % 3 == 0 ? 30.0f : 1.0f + 0.1f * static_cast<float>(i), (i - 90) * kDeg);
  s = top.find();
  EXPECT_EQ(s.source, io::SaturationSource::kCluster);
  EXPECT_EQ(s.value, 30.0f);
  EXPECT_EQ(s.readings, 61u);
}

TEST(Saturation, AStatedMaximumIsUsedUnlessRealReturnsLieAboveIt) {
  // Too few saturated readings for a cluster (a short log), but the log states its laser's maximum.
  auto logWith = [](const std::string& param, const std::vector<float>& far) {
    std::ostringstream log;
    log << "# CARMEN log\n" << param << "\n";
    for (std::size_t k = 0; k < far.size(); ++k) {
      io::CarmenRecord r;
      r.scan.ranges.resize(181);
      for (std::size_t i = 0; i < 181; ++i) r.scan.ranges[i] = 1.0f + 0.02f * static_cast<float>(i);
      r.scan.ranges[k % 181] = far[k];
      r.scan.angle_min = -M_PI / 2;
      r.scan.angle_increment = kDeg;
      io::writeFlaserLine(log, r);
    }
    return log.str();
  };
  TempFile file(".clf");
  file.write(logWith("PARAM robot_front_laser_max 8.0 nohost 0", std::vector<float>(5, 8.191f)));
  io::CarmenLogReader reader(file.path());
  const io::Saturation& s = reader.saturation();
  EXPECT_EQ(s.source, io::SaturationSource::kParam) << io::describe(s);
  EXPECT_EQ(s.value, 8.0f);
  EXPECT_EQ(s.param, "robot_front_laser_max");
  EXPECT_EQ(s.param_line, 2u);
  EXPECT_EQ(s.readings, 5u);
  io::CarmenRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_TRUE(std::isnan(r.scan.ranges[0]));
  EXPECT_EQ(r.scan.ranges[1], 1.02f);

  // edmonton states 10 m while its real returns reach 49 m: the statement is named and ignored.
  std::vector<float> far;
  for (int k = 0; k < 40; ++k) far.push_back(10.5f + static_cast<float>(k));
  file.write(logWith("PARAM robot_front_laser_max 10 nohost 0", far));
  io::CarmenLogReader contradicted(file.path());
  EXPECT_EQ(contradicted.saturation().source, io::SaturationSource::kNone);
  EXPECT_NE(io::describe(contradicted.saturation()).find("PARAM robot_front_laser_max 10 m (line 2) ignored"),
            std::string::npos)
      << io::describe(contradicted.saturation());
  ASSERT_TRUE(contradicted.next(r));
  EXPECT_EQ(r.scan.ranges[0], 10.5f);
}

TEST(SaturationHistogram, ParametersOutOfRangeAreRefusedByName) {
  io::SaturationHistogram h;
  io::SaturationDetection d;
  d.cluster_width = 0.0f;
  EXPECT_THROW(h.find(d), std::invalid_argument);
  d = io::SaturationDetection();
  d.min_peak_ratio = 1.0f;
  try {
    h.find(d);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_peak_ratio must be > 1"), std::string::npos) << e.what();
  }
}
