#include <polarscan/correlative/probability_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <polarscan/common/parameter_range.h>

namespace polarscan {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) throwOutOfRange("probability grid", name, value, range);
}
// Grids larger than this many cells are refused (a return at 10^6 m would allocate terabytes; a pyramid
// holds depth copies).
constexpr double kMaxCells = 5e7;
}  // namespace

void ProbabilityGridConfig::validate() const {
  require(resolution >= 0.001 && resolution <= 1.0, "resolution", resolution, "[0.001, 1]");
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
  // exp(-d^2 / (2 sigma^2)) by d^2 in 1/16 of a cell squared, 0 beyond the kernel.
  const double reach = kernel_radius_ * config_.resolution;
  const double inv = 1.0 / (2.0 * config_.sigma * config_.sigma), unit = config_.resolution * config_.resolution / 16.0;
  kernel_.resize(static_cast<std::size_t>(reach * reach / unit) + 2);
  for (std::size_t i = 0; i < kernel_.size(); ++i)
    kernel_[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::exp(-static_cast<double>(i) * unit * inv)));
  kernel_.back() = 0;
  // Each return, with the segment to the next return when it is close (a single return is a segment of
  // length 0).
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (std::isnan(world[i].x())) continue;
    const bool joined = i + 1 < world.size() && !std::isnan(world[i + 1].x()) &&
                        (world[i + 1] - world[i]).norm() <= config_.max_segment_length;
    stamp(world[i], joined ? world[i + 1] : world[i]);
  }
}

void ProbabilityGrid::stamp(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double r = config_.resolution, reach = kernel_radius_ * r;
  const Eigen::Vector2d lo = a.cwiseMin(b) - origin_ - Eigen::Vector2d::Constant(reach);
  const Eigen::Vector2d hi = a.cwiseMax(b) - origin_ + Eigen::Vector2d::Constant(reach);
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x() / r))), x1 = std::min(width_ - 1, static_cast<int>(hi.x() / r));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y() / r))), y1 = std::min(height_ - 1, static_cast<int>(hi.y() / r));
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double unit = r * r / 16.0;
  const std::size_t beyond = kernel_.size() - 1;
  for (int iy = y0; iy <= y1; ++iy) {
    std::uint8_t* row = &cells_[static_cast<std::size_t>(iy) * width_];
    for (int ix = x0; ix <= x1; ++ix) {
      // The squared distance of the cell's centre to the segment.
      const Eigen::Vector2d c = origin_ + Eigen::Vector2d((ix + 0.5) * r, (iy + 0.5) * r) - a;
      const double t = length2 > 0.0 ? std::clamp(c.dot(d) / length2, 0.0, 1.0) : 0.0;
      const double q = (c - t * d).squaredNorm() / unit;
      const std::uint8_t v = kernel_[std::min(beyond, static_cast<std::size_t>(q))];
      row[ix] = std::max(row[ix], v);
    }
  }
}

}  // namespace polarscan
