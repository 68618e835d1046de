#include <pcl/point_types.h>

#include <polarscan/filters/impl/scan_restoration.hpp>

POLARSCAN_INSTANTIATE_ScanRestoration(pcl::PointXYZ)
POLARSCAN_INSTANTIATE_ScanRestoration(pcl::PointXYZI)
POLARSCAN_INSTANTIATE_ScanRestoration(pcl::PointXYZRGB)
