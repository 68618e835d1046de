# polarscan::pointline: point-to-line alignment (Censi 2008's metric) against a LineField: a LocalMap fitted
# to many scans (SLAM's refinement) or the ScanLines of one scan, and PointToLineRefinement, the
# pcl::Registration that polishes a match with it. Above registration; used by evaluation (the +refine
# methods) and slam.
polarscan_add_library(pointline
  SOURCES src/local_map.cpp src/scan_lines.cpp src/scan_refinement.cpp src/point_to_line_refinement.cpp
  DEPENDS polarscan::registration pcl_registration pcl_common Eigen3::Eigen)
