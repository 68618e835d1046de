# polarscan::evaluation: methods (matcher + optional restoration), metrics, figures. No pcl_io here:
# reading data sets (PCD, CARMEN, bags) lives in polarscan::evaluation_datasets below.
set(_eval_deps polarscan::common polarscan::filters polarscan::registration polarscan::robust polarscan::correlative polarscan::pointline pcl_common pcl_filters pcl_registration pcl_kdtree pcl_search Eigen3::Eigen)
polarscan_add_library(evaluation
  SOURCES src/method.cpp src/method_runner.cpp src/metrics.cpp src/evaluate.cpp
  DEPENDS ${_eval_deps})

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
