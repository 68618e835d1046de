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
# sqrt never sees a negative argument in the inner loops, and nothing here reads floating-point
# exception flags: without errno and trapping math (neither changes a value) the branch-free loops vectorise.
target_compile_options(polarscan_registration PRIVATE -fno-math-errno -fno-trapping-math)
# The orientation search sums thousands of |differences| per shift, the translation step and the final
# evaluation thousands of weighted rows: let those sums reassociate (vectorise).
set_source_files_properties(src/psm_orientation_step.cpp src/psm_translation_step.cpp src/psm_covariance.cpp PROPERTIES
  COMPILE_OPTIONS "-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
