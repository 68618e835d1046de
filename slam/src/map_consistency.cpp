#include <polarscan/slam/map_consistency.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

void ConsistencyConfig::validate() const {
  if (neighbours < 1) throw std::invalid_argument("consistency neighbours must be >= 1");
  if (!(max_distance > 0.0))
    throw std::invalid_argument("consistency max_distance = " + std::to_string(max_distance) + " must be > 0");
  local_map.validate();
  refinement.validate();
}

MapConsistency mapConsistency(const std::vector<std::vector<Eigen::Vector2d>>& points, const std::vector<Pose2>& poses,
                              const ConsistencyConfig& config) {
  config.validate();
  if (points.size() != poses.size())
    throw std::invalid_argument("mapConsistency: " + std::to_string(points.size()) + " scans for " +
                                std::to_string(poses.size()) + " poses");
  MapConsistency out;
  const std::size_t w = config.neighbours;
  double sum = 0.0, shift_t = 0.0, shift_r = 0.0;
  LocalMap map(config.local_map);
  for (std::size_t c = w; c + w < points.size(); ++c) {
    map.clear();
    for (std::size_t k = c - w; k <= c + w; ++k)
      if (k != c) map.insert(points[k], between(poses[c], poses[k]));
    for (const Eigen::Vector2d& p : points[c]) {
      ++out.returns;
      const std::optional<MapLine> line = map.line(p);
      if (!line) continue;
      const double d = std::abs(line->normal.dot(p - line->centroid));
      if (!(d <= config.max_distance)) continue;
      sum += d;
      ++out.matched;
    }
    ++out.scans;
    const Refinement r = refineScan(map, points[c], Pose2::Zero(), config.refinement);
    if (!r.converged) continue;
    shift_t += r.pose.head<2>().norm();
    shift_r += std::abs(r.pose.z());
    ++out.refined;
  }
  if (out.matched > 0) out.mean_distance = sum / static_cast<double>(out.matched);
  if (out.refined > 0) {
    out.mean_shift_translation = shift_t / static_cast<double>(out.refined);
    out.mean_shift_rotation = shift_r / static_cast<double>(out.refined);
  }
  return out;
}

}  // namespace slam
}  // namespace polarscan
