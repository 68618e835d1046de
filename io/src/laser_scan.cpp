#include <polarscan/io/laser_scan.h>

#include <cmath>

#include <pcl/point_types.h>

namespace polarscan {
namespace io {

ScanGeometry LaserScan::geometry() const {
  ScanGeometry g;
  g.angle_min = angle_min;
  g.angle_increment = angle_increment;
  g.beam_count = ranges.size();
  return g;
}

bool LaserScan::isReturn(float r) const { return std::isfinite(r) && r >= range_min && r < range_max; }

PolarScan toPolarScan(const LaserScan& scan) {
  PolarScan polar;
  polar.geometry = scan.geometry();
  polar.geometry.validate();
  polar.ranges.reserve(scan.ranges.size());
  for (float r : scan.ranges) polar.ranges.push_back(scan.isReturn(r) ? r : std::numeric_limits<float>::quiet_NaN());
  return polar;
}

LaserScan toLaserScan(const PolarScan& scan, float range_min, float range_max, double timestamp) {
  LaserScan out;
  out.angle_min = scan.geometry.angle_min;
  out.angle_increment = scan.geometry.angle_increment;
  out.range_min = range_min;
  out.range_max = range_max;
  out.ranges = scan.ranges;
  out.timestamp = timestamp;
  return out;
}

#define POLARSCAN_INSTANTIATE_LASER_SCAN(T)                                                          \
  template void toPointCloud<T>(const LaserScan&, pcl::PointCloud<T>&);                              \
  template LaserScan toLaserScan<T>(const pcl::PointCloud<T>&, const ScanGeometry&, float, float);   \
  template LaserScan toLaserScan<T>(const pcl::PointCloud<T>&);
POLARSCAN_INSTANTIATE_LASER_SCAN(pcl::PointXYZ)
POLARSCAN_INSTANTIATE_LASER_SCAN(pcl::PointXYZI)
POLARSCAN_INSTANTIATE_LASER_SCAN(pcl::PointXYZRGB)

}  // namespace io
}  // namespace polarscan
