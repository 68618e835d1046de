#include <polarscan/slam/occupancy_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

namespace {
constexpr int kMaxCells = 1 << 14;
}

void OccupancyGridConfig::validate() const {
  const auto fail = [](const char* name, double v, const char* range) {
    throw std::invalid_argument(std::string("occupancy grid ") + name + " = " + std::to_string(v) +
                                " is out of range (" + range + ")");
  };
  if (!(resolution > 0.0)) fail("resolution", resolution, "> 0");
  if (!(hit_log_odds > 0.0)) fail("hit_log_odds", hit_log_odds, "> 0");
  if (!(miss_log_odds < 0.0)) fail("miss_log_odds", miss_log_odds, "< 0");
  if (!(clamp_log_odds > 0.0)) fail("clamp_log_odds", clamp_log_odds, "> 0");
  if (!(max_range > 0.0)) fail("max_range", max_range, "> 0");
  if (!(margin >= 0.0)) fail("margin", margin, ">= 0");
}

OccupancyGrid::OccupancyGrid(const OccupancyGridConfig& config) : config_(config) { config_.validate(); }

Eigen::Vector2i OccupancyGrid::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d c = (p - origin_) / config_.resolution;
  return Eigen::Vector2i(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())));
}

double OccupancyGrid::probability(int x, int y) const { return 1.0 - 1.0 / (1.0 + std::exp(logOdds(x, y))); }

void OccupancyGrid::add(int x, int y, double log_odds) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
  cells_[i] = static_cast<float>(std::clamp(cells_[i] + log_odds, -config_.clamp_log_odds, config_.clamp_log_odds));
  seen_[i] = 1;
}

void OccupancyGrid::castRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to) {
  // Bresenham from the sensor's cell to (not including) the return's cell.
  int x = from.x(), y = from.y();
  const int dx = std::abs(to.x() - x), dy = -std::abs(to.y() - y);
  const int sx = x < to.x() ? 1 : -1, sy = y < to.y() ? 1 : -1;
  int err = dx + dy;
  while (x != to.x() || y != to.y()) {
    add(x, y, config_.miss_log_odds);
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
  add(to.x(), to.y(), config_.hit_log_odds);
}

void OccupancyGrid::build(const std::vector<PolarScan>& scans, const std::vector<Pose2>& poses) {
  if (scans.size() != poses.size())
    throw std::invalid_argument("occupancy grid: " + std::to_string(scans.size()) + " scans but " +
                                std::to_string(poses.size()) + " poses");
  // World points of every usable return, and the extent.
  std::vector<std::pair<Eigen::Vector2d, std::vector<Eigen::Vector2d>>> rays(scans.size());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const Pose2& p = poses[s];
    if (!p.allFinite()) continue;
    rays[s].first = p.head<2>();
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    const double c = std::cos(p.z()), sn = std::sin(p.z());
    for (std::size_t i = 0; i < scans[s].ranges.size(); ++i) {
      const double r = scans[s].ranges[i];
      if (!std::isfinite(r) || r <= 0.0 || r > config_.max_range) continue;
      const double b = scans[s].geometry.bearing(i);
      const Eigen::Vector2d q(r * std::cos(b), r * std::sin(b));
      const Eigen::Vector2d w(p.x() + c * q.x() - sn * q.y(), p.y() + sn * q.x() + c * q.y());
      rays[s].second.push_back(w);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  if (!lo.allFinite()) lo = hi = Eigen::Vector2d::Zero();
  origin_ = lo - Eigen::Vector2d::Constant(config_.margin);
  const Eigen::Vector2d size = (hi - lo + Eigen::Vector2d::Constant(2.0 * config_.margin)) / config_.resolution;
  if (!(size.maxCoeff() < kMaxCells))
    throw std::invalid_argument("occupancy grid: the map spans " + std::to_string(size.maxCoeff()) +
                                " cells, more than " + std::to_string(kMaxCells) + " (raise the resolution)");
  width_ = static_cast<int>(std::ceil(size.x())) + 1;
  height_ = static_cast<int>(std::ceil(size.y())) + 1;
  cells_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
  seen_.assign(cells_.size(), 0);
  for (const auto& ray : rays) {
    const Eigen::Vector2i from = cellOf(ray.first);
    for (const Eigen::Vector2d& w : ray.second) castRay(from, cellOf(w));
  }
}

std::vector<std::uint8_t> OccupancyGrid::image() const {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width_) * height_, 205);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      if (!observed(x, y)) continue;
      const double p = probability(x, y);
      std::uint8_t& px = pixels[static_cast<std::size_t>(height_ - 1 - y) * width_ + x];
      px = p > 0.65 ? 0 : p < 0.196 ? 254 : 205;
    }
  return pixels;
}

}  // namespace slam
}  // namespace polarscan
