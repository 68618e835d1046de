#include <polarscan/pointline/local_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <polarscan/common/parameter_range.h>

namespace polarscan {

void LocalMapConfig::validate() const {
  const auto fail = [](const char* name, double value, const char* range) {
    throwOutOfRange("local map", name, value, range);
  };
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) fail("cell_size", cell_size, "> 0");
  if (min_points < 2) fail("min_points", static_cast<double>(min_points), ">= 2");
  if (!(max_flatness > 0.0 && max_flatness <= 1.0)) fail("max_flatness", max_flatness, "0 to 1");
}

LocalMap::LocalMap(const LocalMapConfig& config) : config_(config), slots_(1024) { config_.validate(); }

void LocalMap::clear() {
  std::fill(slots_.begin(), slots_.end(), Slot());
  used_ = 0;
  points_ = 0;
  scans_ = 0;
}

std::size_t LocalMap::slot(long ix, long iy) const {
  // Fibonacci hashing of the two indices; slots_.size() is a power of two.
  const std::uint64_t h = (static_cast<std::uint64_t>(ix) * 0x9E3779B97F4A7C15ULL) ^
                          (static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4FULL);
  return static_cast<std::size_t>((h ^ (h >> 29)) & (slots_.size() - 1));
}

const LocalMap::Moments* LocalMap::find(long ix, long iy) const {
  for (std::size_t i = slot(ix, iy);; i = (i + 1) & (slots_.size() - 1)) {
    const Slot& s = slots_[i];
    if (!s.used) return nullptr;
    if (s.ix == ix && s.iy == iy) return &s.moments;
  }
}

LocalMap::Moments& LocalMap::cell(long ix, long iy) {
  if (2 * (used_ + 1) > slots_.size()) grow();  // at most half full: probes stay short
  for (std::size_t i = slot(ix, iy);; i = (i + 1) & (slots_.size() - 1)) {
    Slot& s = slots_[i];
    if (!s.used) {
      s.used = true;
      s.ix = ix;
      s.iy = iy;
      ++used_;
      return s.moments;
    }
    if (s.ix == ix && s.iy == iy) return s.moments;
  }
}

void LocalMap::grow() {
  std::vector<Slot> old(2 * slots_.size());
  old.swap(slots_);
  used_ = 0;
  for (const Slot& s : old)
    if (s.used) cell(s.ix, s.iy) = s.moments;
}

void LocalMap::insert(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& pose) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  for (const Eigen::Vector2d& p : points) {
    const double x = pose.x() + c * p.x() - s * p.y(), y = pose.y() + s * p.x() + c * p.y();
    Moments& m = cell(static_cast<long>(std::floor(x / config_.cell_size)), static_cast<long>(std::floor(y / config_.cell_size)));
    // Raw moments: at |x| = 20 m the scatter's rounding error is about x^2 * 1e-16 = 4e-14 m^2, far under
    // the (1 cm)^2 range noise.
    m.n += 1.0;
    m.x += x;
    m.y += y;
    m.xx += x * x;
    m.xy += x * y;
    m.yy += y * y;
    ++points_;
  }
  ++scans_;
}

std::optional<MapLine> LocalMap::line(const Eigen::Vector2d& point) const {
  // The moments of the 2 x 2 cells whose centres surround the point, bilinearly weighted by the point's place
  // between those centres: the fitted line moves continuously with the point, so Gauss-Newton converges.
  const double u = point.x() / config_.cell_size - 0.5, v = point.y() / config_.cell_size - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const long ix = static_cast<long>(fu), iy = static_cast<long>(fv);
  const double au = u - fu, av = v - fv;
  Moments sum;
  for (long dx = 0; dx <= 1; ++dx)
    for (long dy = 0; dy <= 1; ++dy) {
      const Moments* found = find(ix + dx, iy + dy);
      if (!found) continue;
      const Moments& m = *found;
      const double w = (dx ? au : 1.0 - au) * (dy ? av : 1.0 - av);
      sum.n += w * m.n;
      sum.x += w * m.x;
      sum.y += w * m.y;
      sum.xx += w * m.xx;
      sum.xy += w * m.xy;
      sum.yy += w * m.yy;
      sum.count += m.n;
    }
  if (sum.count < static_cast<double>(config_.min_points) || !(sum.n > 1e-9)) return std::nullopt;
  const double mx = sum.x / sum.n, my = sum.y / sum.n;
  const double cxx = sum.xx / sum.n - mx * mx, cxy = sum.xy / sum.n - mx * my, cyy = sum.yy / sum.n - my * my;
  // Eigenvalues of the 2 x 2 scatter; the normal is the eigenvector of the smaller one.
  const double half_trace = 0.5 * (cxx + cyy);
  const double radius = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double large = half_trace + radius, small = std::max(0.0, half_trace - radius);
  if (!(large > 0.0) || small > config_.max_flatness * large) return std::nullopt;
  // Both rows of (C - small I) v = 0 give the normal, (cxy, small - cxx) and (small - cyy, cxy): the longer
  // is the better conditioned (one of them vanishes for an axis-aligned line).
  Eigen::Vector2d a(cxy, small - cxx), b(small - cyy, cxy);
  Eigen::Vector2d normal = a.squaredNorm() >= b.squaredNorm() ? a : b;
  const double length = normal.norm();
  if (!(length > 0.0)) return std::nullopt;
  MapLine line;
  line.centroid = Eigen::Vector2d(mx, my);
  line.normal = normal / length;
  line.points = static_cast<std::size_t>(sum.count);
  return line;
}

}  // namespace polarscan
