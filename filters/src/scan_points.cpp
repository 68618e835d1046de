#include <polarscan/filters/scan_points.h>

#include <cmath>
#include <limits>

namespace polarscan {

void toScanPoints(const PolarScan& scan, ScanPoints& points) {
  const std::size_t n = scan.ranges.size();
  points.resize(n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (std::isfinite(r) && r > 0.0) {
      const double a = scan.geometry.bearing(i);
      points[i] = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    } else {
      points[i] = Eigen::Vector2d(nan, nan);
    }
  }
}

}  // namespace polarscan
