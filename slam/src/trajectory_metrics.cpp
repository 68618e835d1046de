#include <polarscan/slam/trajectory_metrics.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>

#include <polarscan/slam/timestamps.h>

namespace polarscan {
namespace slam {

ErrorStatistics errorStatistics(const std::vector<evaluation::PoseError>& errors) {
  ErrorStatistics s;
  s.count = errors.size();
  if (errors.empty()) return s;
  for (const auto& e : errors) {
    s.mean_translation += e.translation;
    s.mean_rotation += e.rotation;
    s.max_translation = std::max(s.max_translation, e.translation);
  }
  const double n = static_cast<double>(errors.size());
  s.mean_translation /= n;
  s.mean_rotation /= n;
  if (errors.size() > 1) {
    for (const auto& e : errors) {
      s.std_translation += (e.translation - s.mean_translation) * (e.translation - s.mean_translation);
      s.std_rotation += (e.rotation - s.mean_rotation) * (e.rotation - s.mean_rotation);
    }
    s.std_translation = std::sqrt(s.std_translation / (n - 1.0));
    s.std_rotation = std::sqrt(s.std_rotation / (n - 1.0));
  }
  return s;
}

RelationEvaluation evaluateRelations(const Trajectory& trajectory, const std::vector<io::Relation>& relations,
                                     double tolerance) {
  const TimestampCheck check = checkTimestamps(trajectory.times);
  if (!check.usable())
    throw std::invalid_argument("cannot pair relations (keyed by time) with the trajectory's poses: its " +
                                check.describe());
  RelationEvaluation out;
  for (std::size_t k = 0; k < relations.size(); ++k) {
    const io::Relation& r = relations[k];
    const long i1 = io::findNearestTimestamp(trajectory.times, r.t1, tolerance);
    const long i2 = io::findNearestTimestamp(trajectory.times, r.t2, tolerance);
    if (i1 < 0 || i2 < 0) {
      ++out.missing;
      continue;
    }
    const Pose2 estimate = between(trajectory.poses[i1], trajectory.poses[i2]);
    out.errors.push_back(evaluation::poseError(estimate, Pose2(r.x, r.y, r.yaw)));
    out.relation_index.push_back(k);
  }
  out.statistics = errorStatistics(out.errors);
  return out;
}

ScanPoses associateScans(const Trajectory& trajectory, const std::vector<double>& log_times, double tolerance) {
  ScanPoses out;
  out.pose.assign(log_times.size(), -1);
  const TimestampCheck log = checkTimestamps(log_times), own = checkTimestamps(trajectory.times);
  if (log.usable() && own.usable()) {
    out.by = ScanAssociation::kTime;
    out.reason = "by time";
    for (std::size_t k = 0; k < log_times.size(); ++k)
      out.pose[k] = io::findNearestTimestamp(trajectory.times, log_times[k], tolerance);
    return out;
  }
  const std::string why = log.usable() ? "the trajectory's " + own.describe() : "the log's " + log.describe();
  if (!trajectory.scans.empty()) {
    out.by = ScanAssociation::kScanIndex;
    out.reason = "by scan index (" + why + ")";
    for (std::size_t i = 0; i < trajectory.scans.size(); ++i) {
      if (trajectory.scans[i] >= log_times.size())
        throw std::invalid_argument("scan index " + std::to_string(trajectory.scans[i]) + " of pose " +
                                    std::to_string(i) + " lies beyond the log's " + std::to_string(log_times.size()) +
                                    " scans");
      out.pose[trajectory.scans[i]] = static_cast<long>(i);
    }
    return out;
  }
  if (trajectory.poses.size() != log_times.size())
    throw std::invalid_argument("cannot pair the poses with the log's scans: " + why + ", and the trajectory has no "
                                "scan index column and " + std::to_string(trajectory.poses.size()) + " poses for " +
                                std::to_string(log_times.size()) + " scans");
  out.by = ScanAssociation::kLineOrder;
  out.reason = "by line order (" + why + "; the trajectory has no scan index column)";
  for (std::size_t k = 0; k < log_times.size(); ++k) out.pose[k] = static_cast<long>(k);
  return out;
}

Trajectory chainRelations(const std::vector<io::Relation>& relations, double max_gap) {
  if (!(max_gap > 0.0)) throw std::invalid_argument("chainRelations: max_gap must be > 0 s");
  std::map<double, std::vector<std::pair<double, Pose2>>> joined;  // time -> (other time, its pose seen from here)
  for (const io::Relation& r : relations) {
    if (std::abs(r.t2 - r.t1) > max_gap) continue;
    const Pose2 z(r.x, r.y, r.yaw);
    joined[r.t1].emplace_back(r.t2, z);
    joined[r.t2].emplace_back(r.t1, inversePlanarPose(z));
  }
  if (joined.empty()) throw std::invalid_argument("chainRelations: no relation within " + std::to_string(max_gap) + " s");
  std::map<double, Pose2> placed{{joined.begin()->first, Pose2::Zero()}};
  std::deque<double> queue{joined.begin()->first};
  while (!queue.empty()) {
    const double t = queue.front();
    queue.pop_front();
    for (const auto& [other, z] : joined[t])
      if (placed.emplace(other, compose(placed[t], z)).second) queue.push_back(other);
  }
  Trajectory out;
  for (const auto& [t, pose] : placed) {
    out.times.push_back(t);
    out.poses.push_back(pose);
  }
  return out;
}

AbsoluteTrajectoryError absoluteTrajectoryError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth) {
  if (estimate.size() != truth.size() || estimate.empty())
    throw std::invalid_argument("absolute trajectory error: " + std::to_string(estimate.size()) + " estimated and " +
                                std::to_string(truth.size()) + " true poses");
  Eigen::Vector2d ce = Eigen::Vector2d::Zero(), ct = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    ce += estimate[i].head<2>();
    ct += truth[i].head<2>();
  }
  ce /= static_cast<double>(estimate.size());
  ct /= static_cast<double>(truth.size());
  // The rotation that best maps the centred estimate onto the centred truth (2D Umeyama without scale).
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Vector2d a = estimate[i].head<2>() - ce, b = truth[i].head<2>() - ct;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
  }
  const double angle = std::atan2(cross, dot);
  const double c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2d t = ct - Eigen::Vector2d(c * ce.x() - s * ce.y(), s * ce.x() + c * ce.y());
  AbsoluteTrajectoryError out;
  out.alignment = Pose2(t.x(), t.y(), angle);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double e = (compose(out.alignment, estimate[i]).head<2>() - truth[i].head<2>()).norm();
    sum2 += e * e;
    out.mean += e;
    out.max = std::max(out.max, e);
  }
  out.rmse = std::sqrt(sum2 / static_cast<double>(estimate.size()));
  out.mean /= static_cast<double>(estimate.size());
  return out;
}

ErrorStatistics relativePoseError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth, std::size_t step) {
  if (estimate.size() != truth.size() || step < 1)
    throw std::invalid_argument("relative pose error: " + std::to_string(estimate.size()) + " estimated and " +
                                std::to_string(truth.size()) + " true poses, step " + std::to_string(step));
  std::vector<evaluation::PoseError> errors;
  for (std::size_t i = 0; i + step < estimate.size(); ++i)
    errors.push_back(evaluation::poseError(between(estimate[i], estimate[i + step]), between(truth[i], truth[i + step])));
  return errorStatistics(errors);
}

}  // namespace slam
}  // namespace polarscan
