#include <pcl/point_types.h>

#include <polarscan/pointline/impl/point_to_line_refinement.hpp>

template class polarscan::PointToLineRefinement<pcl::PointXYZ, pcl::PointXYZ>;
template class polarscan::PointToLineRefinement<pcl::PointXYZI, pcl::PointXYZI>;
