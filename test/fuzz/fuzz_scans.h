// Scans, grids, guesses and parameters drawn from the fuzz input for the algorithm harnesses.
#pragma once

#include <cmath>
#include <limits>

#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/common/scan_geometry.h>

namespace polarscan {
namespace fuzz {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** \brief A double that is usually in [lo, hi] and sometimes hostile: 0, negative, huge, inf, NaN. */
inline double hostileDouble(FuzzedDataProvider& in, double lo, double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 15)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 0.0;
    case 4: return -in.ConsumeFloatingPointInRange<double>(0.0, 1e6);
    case 5: return in.ConsumeFloatingPointInRange<double>(0.0, 1e12);
    default: return in.ConsumeFloatingPointInRange<double>(lo, hi);
  }
}

/** \brief A range reading: mostly a wall-like profile with noise, sometimes no return, dust (mm), inf,
  * negative or huge. */
inline float hostileRange(FuzzedDataProvider& in, double base) {
  switch (in.ConsumeIntegralInRange<int>(0, 19)) {
    case 0: return std::numeric_limits<float>::quiet_NaN();
    case 1: return std::numeric_limits<float>::infinity();
    case 2: return in.ConsumeFloatingPointInRange<float>(0.0f, 0.02f);  // dust on the window
    case 3: return -in.ConsumeFloatingPointInRange<float>(0.0f, 10.0f);
    case 4: return in.ConsumeFloatingPointInRange<float>(0.0f, 1e30f);
    case 5: return 0.0f;
    default: return static_cast<float>(base + in.ConsumeFloatingPointInRange<double>(-0.5, 0.5));
  }
}

/** \brief A grid: usually a scanner's (up to 720 beams over up to 360 deg), sometimes invalid. */
inline ScanGeometry fuzzGeometry(FuzzedDataProvider& in) {
  ScanGeometry g;
  g.beam_count = in.ConsumeIntegralInRange<std::size_t>(0, 720);
  const double fov = in.ConsumeBool() ? M_PI : hostileDouble(in, 0.1, 2.0 * M_PI);
  g.angle_increment = g.beam_count > 1 ? fov / static_cast<double>(g.beam_count - 1) : fov;
  g.angle_min = in.ConsumeBool() ? -0.5 * fov : hostileDouble(in, -M_PI, M_PI);
  return g;
}

/** \brief A cloud of one point per beam on `g` (NaN for no return), or with the invalid beams dropped, or
  * raw points anywhere (not a scan at all). Ranges follow a room-like profile so matches can succeed. */
inline Cloud::Ptr fuzzScanCloud(FuzzedDataProvider& in, const ScanGeometry& g, double room) {
  Cloud::Ptr cloud(new Cloud);
  const int layout = in.ConsumeIntegralInRange<int>(0, 5);
  const std::size_t n = std::min<std::size_t>(g.beam_count, 720);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n && in.remaining_bytes() > 0; ++i) {
    if (layout == 5) {  // arbitrary points
      cloud->push_back(pcl::PointXYZ(static_cast<float>(hostileDouble(in, -10, 10)),
                                     static_cast<float>(hostileDouble(in, -10, 10)), 0.0f));
      continue;
    }
    const double b = g.bearing(i);
    const double wall = room / std::max(0.2, std::abs(std::cos(b))) * (1.0 + 0.2 * std::sin(3.0 * b));
    const float r = hostileRange(in, std::min(wall, 3.0 * room));
    if (std::isfinite(r) && r > 0.0f) {
      cloud->push_back(pcl::PointXYZ(static_cast<float>(r * std::cos(b)), static_cast<float>(r * std::sin(b)), 0.0f));
    } else if (layout != 4) {  // layout 4 drops invalid beams, as laser_geometry does
      cloud->push_back(pcl::PointXYZ(nan, nan, nan));
    }
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = false;
  return cloud;
}

/** \brief A guess (x, y, theta): usually within a metre and 30 deg, sometimes hostile. */
inline Eigen::Vector3d fuzzGuess(FuzzedDataProvider& in) {
  if (in.ConsumeBool()) return Eigen::Vector3d::Zero();
  return {hostileDouble(in, -1.0, 1.0), hostileDouble(in, -1.0, 1.0), hostileDouble(in, -0.5, 0.5)};
}

}  // namespace fuzz
}  // namespace polarscan
