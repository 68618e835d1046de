add_executable(robust_bench ${CMAKE_CURRENT_LIST_DIR}/robust_bench.cpp)
target_link_libraries(robust_bench PRIVATE polarscan::robust polarscan::simulation
  pcl_registration pcl_search pcl_kdtree pcl_filters benchmark::benchmark)
# Eigen inside PCL ICP trips GCC 12 -Warray-bounds false positives (system headers, not our code).
target_compile_options(robust_bench PRIVATE ${POLARSCAN_WARNINGS} -Wno-array-bounds)
