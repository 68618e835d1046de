#pragma once

#include <optional>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief One scan as the SLAM front end consumes it: the ranges, when they were taken and, where the log
  * has it, the robot's odometry pose at that time (any fixed frame: only differences are used). */
struct ScanFrame {
  /** \brief Acquisition time [s]; used for time steps only while strictly increasing along a sequence, else
    * scan order is the key (OdometryConfig::use_timestamps, checkTimestamps()). */
  double timestamp = 0.0;
  /** \brief The scan (one range per beam, NaN for no return). */
  PolarScan scan;
  /** \brief Odometry pose of the sensor [m, m, rad]; empty when the log has none (constant velocity is used). */
  std::optional<Pose2> odometry;
};

}  // namespace slam
}  // namespace polarscan
