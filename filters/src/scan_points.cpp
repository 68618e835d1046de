#include <polarscan/filters/scan_points.h>

#include <cmath>
#include <limits>

namespace polarscan {

void bearingDirections(const ScanGeometry& geometry, ScanPoints& directions) {
  directions.resize(geometry.beam_count);
  for (std::size_t i = 0; i < geometry.beam_count; ++i) {
    const double a = geometry.bearing(i);
    directions[i] = Eigen::Vector2d(std::cos(a), std::sin(a));
  }
}

void toScanPoints(const PolarScan& scan, const ScanPoints& directions, ScanPoints& points) {
  const std::size_t n = scan.ranges.size();
  points.resize(n);
  const Eigen::Vector2d none = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    points[i] = (std::isfinite(r) && r > 0.0) ? Eigen::Vector2d(r * directions[i]) : none;
  }
}

void toScanPoints(const PolarScan& scan, ScanPoints& points) {
  ScanPoints directions;
  bearingDirections(scan.geometry, directions);
  toScanPoints(scan, directions, points);
}

}  // namespace polarscan
