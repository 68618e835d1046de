# polarscan::correlative: the wide-basin matcher (Olson 2009's correlative scan matching, by the branch and
# bound of Hess et al. 2016), with PSM as its refinement in CorrelativeScanMatching. Above registration;
# used by evaluation (the psm+wide method) and slam (front end and loop closures).
polarscan_add_library(correlative
  SOURCES
    src/probability_grid.cpp
    src/max_grid_pyramid.cpp
    src/correlative_scan_matcher.cpp
    src/correlative_scan_matching.cpp
  DEPENDS polarscan::registration pcl_registration pcl_common Eigen3::Eigen)
