# polarscan::evaluation: methods (matcher + optional restoration), metrics, figures. No pcl_io here:
# reading data sets (PCD, CARMEN, bags) lives in polarscan::evaluation_datasets below.
set(_eval_deps polarscan::common polarscan::filters pcl_common pcl_filters pcl_registration pcl_kdtree pcl_search Eigen3::Eigen)
set(_eval_defs "")
# PSM joins the build as soon as its header exists.
if(TARGET polarscan::registration AND EXISTS ${PROJECT_SOURCE_DIR}/registration/include/polarscan/registration/polar_scan_matching.h)
  list(APPEND _eval_deps polarscan::registration)
  list(APPEND _eval_defs POLARSCAN_EVALUATION_HAS_PSM=1)
endif()

polarscan_add_library(evaluation
  SOURCES src/method.cpp src/method_runner.cpp src/metrics.cpp src/evaluate.cpp
  DEPENDS ${_eval_deps})
target_compile_definitions(polarscan_evaluation PUBLIC ${_eval_defs})

# polarscan::evaluation_datasets: the evaluation sets read from disk (simulated pair directories, CARMEN
# logs with relations, GMapping keyframe logs, ROS bags). Links pcl_io through polarscan::io.
if(TARGET polarscan::io AND TARGET polarscan::simulation)
  polarscan_add_library(evaluation_datasets
    SOURCES src/datasets.cpp
    DEPENDS polarscan::evaluation polarscan::io polarscan::simulation)
  if(TARGET polarscan::io_rosbag)
    target_link_libraries(polarscan_evaluation_datasets PRIVATE polarscan::io_rosbag)
    target_compile_definitions(polarscan_evaluation_datasets PRIVATE POLARSCAN_EVALUATION_HAS_ROSBAG=1)
  endif()
endif()

# GCC 12 reports -Warray-bounds false positives inside Eigen's SSE code that PCL's SVD and 2D
# transformation estimators instantiate here (Umeyama.h, xmmintrin.h); our code has none.
set_source_files_properties(src/method_runner.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
