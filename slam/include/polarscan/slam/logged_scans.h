#pragma once

#include <optional>
#include <string>
#include <vector>

#include <polarscan/io/carmen_log.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/scan_frame.h>
#include <polarscan/slam/timestamps.h>

namespace polarscan {
namespace slam {

/** \brief A scan of a log with what the log knows about its pose (target polarscan::slam_io). */
struct LoggedScan {
  ScanFrame frame;
  /** \brief A reference pose to evaluate against, where the log has one: GMapping's corrected pose in the
    * Radish keyframe logs [m, m, rad]; empty otherwise. */
  std::optional<Pose2> reference;
};

/** \brief The scans of a log, in order, as the SLAM front end reads them. */
struct ScanLog {
  std::string source;  ///< the file
  std::vector<LoggedScan> scans;
  /** \brief Where the trajectory starts: the first odometry (or reference) pose; the origin when the log
    * has no poses (a bag). */
  Pose2 origin = Pose2::Zero();
  /** \brief What a CARMEN log was found to saturate at (io::CarmenLogReader::saturation); absent for a bag. */
  std::optional<io::Saturation> saturation;
};

/** \brief Every FLASER/ROBOTLASER1 scan of a CARMEN log (plain or gzip) with its odometry pose
  * (record.odom). \throws io::FormatError naming the file and line. */
ScanLog readCarmenScans(const std::string& path, const io::CarmenLogOptions& options = io::CarmenLogOptions());

/** \brief The keyframes of a GMapping-corrected Radish log (io::KeyframeReader): the odometry is the chain of
  * the raw odometry deltas (never the corrected poses, which are the reference), absent where the log has no
  * ODOM line between two keyframes. \throws io::FormatError naming the file and line. */
ScanLog readKeyframeScans(const std::string& path);

/** \brief The sensor_msgs/LaserScan messages of one topic of a ROS 1 bag; no odometry.
  * \throws io::FormatError (bag missing, topic absent) or std::runtime_error when this build reads no bags. */
ScanLog readBagScans(const std::string& path, const std::string& topic);

/** \brief checkTimestamps() of the log's scans. Where they are not usable, `polarscan odometry` and `slam` (and
  * Python's odometry() and slam_log()) track in scan order: OdometryConfig::use_timestamps false. */
TimestampCheck checkTimestamps(const ScanLog& log);

/** \brief Throws std::invalid_argument "scan I of SOURCE has no reference pose (only keyframe logs have them)"
  * for the first scan of `log` without a reference pose. */
void requireReferencePoses(const ScanLog& log);

/** \brief The occupancy grid of every scan of `log` at its reference pose (GMapping's corrected poses of a
  * keyframe log): `polarscan slam --reference-map`'s reference_map.*, the same grid as the SLAM map.
  * \throws std::invalid_argument as requireReferencePoses(), or as OccupancyGrid for a config out of range. */
OccupancyGrid referenceMap(const ScanLog& log, const OccupancyGridConfig& config = OccupancyGridConfig());

}  // namespace slam
}  // namespace polarscan
