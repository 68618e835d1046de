#include <polarscan/correlative/probability_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace polarscan {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) throw std::invalid_argument(std::string("probability grid ") + name + " = " + std::to_string(value) +
                                       " is out of range (" + range + ")");
}
// Grids larger than this many cells are refused (a return at 10^6 m would allocate terabytes).
constexpr double kMaxCells = 4e8;
}  // namespace

void ProbabilityGridConfig::validate() const {
  require(resolution > 0.0 && resolution <= 1.0, "resolution", resolution, "(0, 1]");
  require(sigma > 0.0 && std::isfinite(sigma), "sigma", sigma, "> 0");
  require(max_segment_length >= 0.0 && std::isfinite(max_segment_length), "max_segment_length", max_segment_length,
          ">= 0");
}

ProbabilityGrid::ProbabilityGrid(const std::vector<PlacedScan>& scans, const ProbabilityGridConfig& config)
    : config_((config.validate(), config)) {
  // The returns in the grid frame, NaN between polylines.
  std::vector<Eigen::Vector2d> world;
  const Eigen::Vector2d gap(std::numeric_limits<double>::quiet_NaN(), 0.0);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const PlacedScan& s : scans) {
    const double c = std::cos(s.pose.z()), sn = std::sin(s.pose.z());
    for (const Eigen::Vector2d& p : s.points) {
      if (!p.allFinite()) {
        world.push_back(gap);
        continue;
      }
      const Eigen::Vector2d w(s.pose.x() + c * p.x() - sn * p.y(), s.pose.y() + sn * p.x() + c * p.y());
      if (!w.allFinite()) {
        world.push_back(gap);
        continue;
      }
      world.push_back(w);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    world.push_back(gap);
  }
  kernel_radius_ = static_cast<int>(std::ceil(3.0 * config_.sigma / config_.resolution));
  if (!(lo.x() <= hi.x())) return;  // no return: an empty grid, every value 0
  const double margin = (kernel_radius_ + 1) * config_.resolution;
  origin_ = lo - Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d size = (hi - lo + Eigen::Vector2d::Constant(2.0 * margin)) / config_.resolution;
  if (!(size.x() * size.y() <= kMaxCells))
    throw std::invalid_argument("probability grid: the returns span " + std::to_string(hi.x() - lo.x()) + " x " +
                                std::to_string(hi.y() - lo.y()) + " m, more than " + std::to_string(kMaxCells) +
                                " cells at " + std::to_string(config_.resolution) + " m");
  width_ = static_cast<int>(std::ceil(size.x())) + 1;
  height_ = static_cast<int>(std::ceil(size.y())) + 1;
  cells_.assign(static_cast<std::size_t>(width_) * height_, 0);
  // Each return, and samples every half cell along the segment to the next return when it is close.
  const double step = 0.5 * config_.resolution;
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (std::isnan(world[i].x())) continue;
    stamp(world[i]);
    if (i + 1 >= world.size() || std::isnan(world[i + 1].x())) continue;
    const Eigen::Vector2d d = world[i + 1] - world[i];
    const double length = d.norm();
    if (!(length <= config_.max_segment_length)) continue;
    const int samples = static_cast<int>(length / step);
    for (int k = 1; k < samples; ++k) stamp(world[i] + d * (static_cast<double>(k) / samples));
  }
}

void ProbabilityGrid::stamp(const Eigen::Vector2d& p) {
  const double r = config_.resolution;
  const double fx = (p.x() - origin_.x()) / r, fy = (p.y() - origin_.y()) / r;
  const int cx = static_cast<int>(std::floor(fx)), cy = static_cast<int>(std::floor(fy));
  const double inv = 1.0 / (2.0 * config_.sigma * config_.sigma);
  for (int iy = std::max(0, cy - kernel_radius_); iy <= std::min(height_ - 1, cy + kernel_radius_); ++iy) {
    const double dy = (iy + 0.5 - fy) * r;
    std::uint8_t* row = &cells_[static_cast<std::size_t>(iy) * width_];
    for (int ix = std::max(0, cx - kernel_radius_); ix <= std::min(width_ - 1, cx + kernel_radius_); ++ix) {
      const double dx = (ix + 0.5 - fx) * r;
      const auto v = static_cast<std::uint8_t>(std::lround(255.0 * std::exp(-(dx * dx + dy * dy) * inv)));
      row[ix] = std::max(row[ix], v);
    }
  }
}

}  // namespace polarscan
