add_executable(restoration_bench ${CMAKE_CURRENT_LIST_DIR}/restoration_bench.cpp)
target_link_libraries(restoration_bench PRIVATE polarscan::filters polarscan::registration polarscan::simulation
  pcl_registration pcl_search pcl_kdtree benchmark::benchmark)
target_compile_options(restoration_bench PRIVATE ${POLARSCAN_WARNINGS})
