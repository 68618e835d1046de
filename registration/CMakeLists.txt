polarscan_add_library(registration
  SOURCES
    src/psm_config.cpp
    src/psm_result.cpp
    src/polar_preprocessing.cpp
    src/polar_projection.cpp
    src/psm_translation_step.cpp
    src/psm_orientation_step.cpp
    src/psm_covariance.cpp
    src/polar_scan_matcher.cpp
    src/polar_scan_matching.cpp
  DEPENDS polarscan::common pcl_registration pcl_search pcl_kdtree pcl_common Eigen3::Eigen)
