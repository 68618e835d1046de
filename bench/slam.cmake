add_executable(slam_bench ${CMAKE_CURRENT_LIST_DIR}/slam_bench.cpp)
target_link_libraries(slam_bench PRIVATE polarscan::slam polarscan::slam_io polarscan::simulation
  pcl_registration pcl_search pcl_kdtree pcl_filters benchmark::benchmark)
target_compile_definitions(slam_bench PRIVATE POLARSCAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  POLARSCAN_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
# Eigen inside PCL ICP trips GCC 12 -Warray-bounds false positives (system headers, not our code).
target_compile_options(slam_bench PRIVATE ${POLARSCAN_WARNINGS} -Wno-array-bounds)
