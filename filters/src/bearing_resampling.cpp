#include <polarscan/filters/bearing_resampling.h>

#include <cmath>
#include <limits>

namespace polarscan {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

bool intersectRayWithPolyline(const Eigen::Vector2d& u, const Eigen::Vector2d* vertices, std::size_t count,
                              double& range) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const Eigen::Vector2d& a = vertices[k];
    const Eigen::Vector2d edge = vertices[k + 1] - a;
    const double denom = cross(u, edge);
    if (std::abs(denom) <= 1e-12 * edge.norm()) continue;  // parallel to the ray
    const double t = cross(a, edge) / denom;  // range along the ray
    const double s = cross(a, u) / denom;     // position along the edge
    if (t > 0.0 && s >= 0.0 && s <= 1.0 && t < best) best = t;
  }
  if (!std::isfinite(best)) return false;
  range = best;
  return true;
}

}  // namespace polarscan
