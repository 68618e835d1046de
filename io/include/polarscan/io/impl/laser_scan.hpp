#pragma once

#include <polarscan/common/scan_cloud.h>
#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace io {

template <typename PointT>
void toPointCloud(const LaserScan& scan, pcl::PointCloud<PointT>& cloud) {
  ::polarscan::fromPolarScan(toPolarScan(scan), cloud);
}

template <typename PointT>
LaserScan toLaserScan(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, float range_min,
                      float range_max) {
  ScanCloudOptions options;
  options.min_valid_points = 0;  // the grid is given: an empty or single-point scan is still a scan
  return toLaserScan(::polarscan::toPolarScan(cloud, geometry, options), range_min, range_max);
}

template <typename PointT>
LaserScan toLaserScan(const pcl::PointCloud<PointT>& cloud) {
  return toLaserScan(::polarscan::toPolarScan(cloud));
}

}  // namespace io
}  // namespace polarscan
