# polarscan::evaluation: methods (matcher + optional restoration), metrics, figures. No pcl_io here:
# reading data sets (PCD, CARMEN, bags) lives in polarscan::evaluation_datasets below.
set(_eval_deps polarscan::common pcl_common pcl_filters pcl_registration pcl_kdtree pcl_search Eigen3::Eigen)
set(_eval_defs "")
# PSM and restoration join the build as soon as their libraries exist.
if(TARGET polarscan::registration AND EXISTS ${PROJECT_SOURCE_DIR}/registration/include/polarscan/registration/polar_scan_matching.h)
  list(APPEND _eval_deps polarscan::registration)
  list(APPEND _eval_defs POLARSCAN_EVALUATION_HAS_PSM=1)
endif()
if(TARGET polarscan::filters AND EXISTS ${PROJECT_SOURCE_DIR}/filters/include/polarscan/filters/scan_restoration.h)
  list(APPEND _eval_deps polarscan::filters)
  list(APPEND _eval_defs POLARSCAN_EVALUATION_HAS_RESTORATION=1)
endif()

polarscan_add_library(evaluation
  SOURCES src/method.cpp src/method_runner.cpp
  DEPENDS ${_eval_deps})
target_compile_definitions(polarscan_evaluation PUBLIC ${_eval_defs})
# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE code that PCL's SVD and 2D
# transformation estimators instantiate here (Umeyama.h, xmmintrin.h); our code has none.
set_source_files_properties(src/method_runner.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
