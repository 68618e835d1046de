find_package(benchmark REQUIRED)
# Benchmarks: each *_bench.cpp here is one Google Benchmark program, linked as listed in bench/*.cmake.
file(GLOB POLARSCAN_BENCH_LISTS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(list ${POLARSCAN_BENCH_LISTS})
  include(${list})
endforeach()
