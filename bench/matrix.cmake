add_executable(matrix_bench ${CMAKE_CURRENT_LIST_DIR}/matrix_bench.cpp)
target_link_libraries(matrix_bench PRIVATE polarscan::evaluation polarscan::simulation benchmark::benchmark)
target_compile_options(matrix_bench PRIVATE ${POLARSCAN_WARNINGS})
