polarscan_add_library(common
  SOURCES src/scan_geometry.cpp src/scan_cloud.cpp
  DEPENDS pcl_common Eigen3::Eigen)
