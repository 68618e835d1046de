#include <pcl/point_types.h>

#include <polarscan/correlative/impl/correlative_scan_matching.hpp>

template class polarscan::CorrelativeScanMatching<pcl::PointXYZ, pcl::PointXYZ>;
template class polarscan::CorrelativeScanMatching<pcl::PointXYZI, pcl::PointXYZI>;
