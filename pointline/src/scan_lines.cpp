#include <polarscan/pointline/scan_lines.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <polarscan/common/angle.h>
#include <polarscan/common/parameter_range.h>

namespace polarscan {

void ScanLinesConfig::validate() const {
  if (!(search_radius > 0.0) || !std::isfinite(search_radius))
    throwOutOfRange("scan lines", "search_radius", search_radius, "> 0, finite");
  if (!(segment_length > 0.0)) throwOutOfRange("scan lines", "segment_length", segment_length, "> 0");
  if (!(segment_ratio >= 0.0)) throwOutOfRange("scan lines", "segment_ratio", segment_ratio, ">= 0");
}

ScanLines::ScanLines(const std::vector<Eigen::Vector2d>& returns, const ScanLinesConfig& config)
    : config_(config), returns_(returns) {
  config_.validate();
  for (Eigen::Vector2d& p : returns_)
    if (!p.allFinite() || p.isZero()) p.setConstant(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < returns_.size(); ++i)
    if (returns_[i].allFinite()) order_.push_back(i);
  const auto bearing = [this](std::size_t i) { return std::atan2(returns_[i].y(), returns_[i].x()); };
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return bearing(a) < bearing(b); });
  bearings_.reserve(order_.size());
  for (const std::size_t i : order_) bearings_.push_back(bearing(i));
}

bool ScanLines::isSurface(std::size_t a, std::size_t b) const {
  if (!returns_[b].allFinite()) return false;
  const double length = (returns_[a] - returns_[b]).norm();
  const double range = std::min(returns_[a].norm(), returns_[b].norm());
  return length > 0.0 && length <= std::max(config_.segment_length, config_.segment_ratio * range);
}

std::optional<MapLine> ScanLines::line(const Eigen::Vector2d& point) const {
  if (!point.allFinite() || bearings_.empty()) return std::nullopt;
  // Outwards from the point's bearing, each way, until the bearing alone puts a return farther than the
  // nearest so far: a return at bearing difference d lies at least |point| sin(d) away (d < 90 deg).
  const double range = point.norm(), phi = std::atan2(point.y(), point.x());
  const std::size_t n = bearings_.size();
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(bearings_.begin(), bearings_.end(), phi) - bearings_.begin());
  std::size_t nearest = returns_.size();
  double best = config_.search_radius * config_.search_radius;
  // The bearing difference beyond which no return can beat `best`.
  const auto reach = [range](double squared) {
    const double r = std::sqrt(squared);
    return r >= range ? M_PI / 2.0 : std::asin(r / range);
  };
  double limit = reach(best);
  for (const int way : {1, -1}) {
    for (std::size_t step = 0; step < n; ++step) {
      // Index `step` beams from `first` (way 1) or `step + 1` before it (way -1), wrapping round a full turn.
      const std::size_t k = way > 0 ? (first + step) % n : (first + n - 1 - step) % n;
      if (std::abs(wrapAngle(bearings_[k] - phi)) > limit) break;
      const double distance = (returns_[order_[k]] - point).squaredNorm();
      if (distance < best) {
        best = distance;
        nearest = order_[k];
        limit = reach(best);
      }
    }
  }
  if (nearest == returns_.size()) return std::nullopt;
  // The nearer of the two beam neighbours that make a surface with it.
  std::size_t other = returns_.size();
  double other_distance = std::numeric_limits<double>::infinity();
  for (const std::size_t neighbour : {nearest - 1, nearest + 1}) {
    // nearest - 1 wraps round for nearest == 0
    if (neighbour >= returns_.size() || !isSurface(nearest, neighbour)) continue;
    const double d = (returns_[neighbour] - point).squaredNorm();
    if (d < other_distance) {
      other_distance = d;
      other = neighbour;
    }
  }
  if (other == returns_.size()) return std::nullopt;
  const Eigen::Vector2d direction = (returns_[other] - returns_[nearest]).normalized();
  MapLine l;
  l.centroid = returns_[nearest];
  l.normal = Eigen::Vector2d(-direction.y(), direction.x());
  l.points = 2;
  return l;
}

}  // namespace polarscan
