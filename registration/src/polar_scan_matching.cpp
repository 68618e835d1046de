#include <pcl/point_types.h>

#include <polarscan/registration/impl/polar_scan_matching.hpp>

template class polarscan::PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>;
template class polarscan::PolarScanMatching<pcl::PointXYZI, pcl::PointXYZI>;
template class polarscan::PolarScanMatching<pcl::PointXYZRGB, pcl::PointXYZRGB>;
