# The Python call overhead (issue 10): only with the Python module (python/), through pybind11's embedding.
if(TARGET polarscan_python)
  add_executable(python_bench ${CMAKE_CURRENT_LIST_DIR}/python_bench.cpp)
  target_link_libraries(python_bench PRIVATE pybind11::embed polarscan::evaluation polarscan::io benchmark::benchmark)
  target_compile_options(python_bench PRIVATE ${POLARSCAN_WARNINGS})
  target_compile_definitions(python_bench PRIVATE POLARSCAN_PYTHON_DIR="$<TARGET_FILE_DIR:polarscan_python>"
    POLARSCAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_dependencies(python_bench polarscan_python)
endif()
