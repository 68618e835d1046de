#include <polarscan/slam/logged_scans.h>

#include <cmath>
#include <stdexcept>

#include <polarscan/io/keyframes.h>
#include <polarscan/io/laser_scan.h>
#ifdef POLARSCAN_SLAM_HAS_ROSBAG
#include <polarscan/io/rosbag_scans.h>
#endif

namespace polarscan {
namespace slam {

namespace {
Pose2 toPose(const io::Pose2D& p) { return Pose2(p.x, p.y, p.theta); }
bool samePose(const io::Pose2D& a, const io::Pose2D& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(a.theta - b.theta) < 1e-9;
}
}  // namespace

ScanLog readCarmenScans(const std::string& path, const io::CarmenLogOptions& options) {
  ScanLog log;
  log.source = path;
  io::CarmenLogReader reader(path, options);
  io::CarmenRecord record;
  while (reader.next(record)) {
    if (!record.hasScan() || record.type == io::CarmenMessage::kLaserReading) continue;
    LoggedScan s;
    s.frame.timestamp = record.timestamp;
    s.frame.scan = io::toPolarScan(record.scan);
    s.frame.odometry = toPose(record.odom);
    if (log.scans.empty()) log.origin = *s.frame.odometry;
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw io::FormatError(path, 0, "no FLASER or ROBOTLASER1 scan");
  log.saturation = reader.saturation();
  return log;
}

ScanLog readKeyframeScans(const std::string& path) {
  ScanLog log;
  log.source = path;
  io::KeyframeReader reader(path);
  io::Keyframe k;
  std::optional<Pose2> odometry;
  io::Pose2D previous;
  while (reader.next(k)) {
    LoggedScan s;
    s.frame.timestamp = k.scan.timestamp;
    s.frame.scan = io::toPolarScan(k.scan.scan);
    s.reference = toPose(k.corrected);
    if (log.scans.empty()) {
      odometry = toPose(k.corrected);
      log.origin = *odometry;
    } else if (!k.has_odometry || samePose(k.odometry, previous)) {
      odometry.reset();  // no ODOM line since the last keyframe: constant velocity for this one
    } else if (odometry) {
      // The deltas are re-anchored at each keyframe (io/keyframes.h): chaining them is the raw odometry.
      odometry = compose(*odometry, toPose(k.odometry_delta));
    } else {
      odometry = Pose2::Zero();  // a new chain: its first delta has no start to apply to
    }
    s.frame.odometry = odometry;
    previous = k.corrected;
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw io::FormatError(path, 0, "no keyframe (FLASER line)");
  log.saturation = reader.saturation();
  return log;
}

ScanLog readBagScans(const std::string& path, const std::string& topic) {
#ifdef POLARSCAN_SLAM_HAS_ROSBAG
  ScanLog log;
  log.source = path;
  io::RosbagScanReader reader(path, topic);
  io::LaserScan scan;
  while (reader.next(scan)) {
    LoggedScan s;
    s.frame.timestamp = scan.timestamp;
    s.frame.scan = io::toPolarScan(scan);
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw io::FormatError(path, 0, "topic " + topic + " holds no scan");
  return log;
#else
  (void)topic;
  throw std::runtime_error(path + ": this build reads no ROS bags (configure with POLARSCAN_WITH_ROSBAG=ON)");
#endif
}

TimestampCheck checkTimestamps(const ScanLog& log) {
  std::vector<double> times;
  for (const LoggedScan& s : log.scans) times.push_back(s.frame.timestamp);
  return checkTimestamps(times);
}

void requireReferencePoses(const ScanLog& log) {
  for (std::size_t i = 0; i < log.scans.size(); ++i)
    if (!log.scans[i].reference)
      throw std::invalid_argument("scan " + std::to_string(i) + " of " + log.source +
                                  " has no reference pose (only keyframe logs have them)");
}

OccupancyGrid referenceMap(const ScanLog& log, const OccupancyGridConfig& config) {
  requireReferencePoses(log);
  std::vector<PolarScan> scans;
  std::vector<Pose2> poses;
  for (const LoggedScan& s : log.scans) {
    scans.push_back(s.frame.scan);
    poses.push_back(*s.reference);
  }
  OccupancyGrid grid(config);
  grid.build(scans, poses);
  return grid;
}

}  // namespace slam
}  // namespace polarscan
