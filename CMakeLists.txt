cmake_minimum_required(VERSION 3.16)
# C is required: Debian's PCL config pulls in VTK, whose MPI dependency probes the C compiler.
project(polarscan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLARSCAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POLARSCAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(POLARSCAN_WITH_ROSBAG "Read ROS 1 bags (needs librosbag-storage-dev, libsensor-msgs-dev)" ON)

# No -march=native: Debian's PCL is built without it and Eigen's alignment would then disagree.
set(POLARSCAN_WARNINGS -Wall -Wextra)

find_package(PCL 1.10 REQUIRED COMPONENTS common filters kdtree search registration io)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options iostreams)

include(GNUInstallDirs)
include(cmake/PolarscanTargets.cmake)
include(cmake/PolarscanSanitizers.cmake)

add_subdirectory(common)
add_subdirectory(simulation)
add_subdirectory(registration)
add_subdirectory(filters)
add_subdirectory(robust)
add_subdirectory(io)
add_subdirectory(evaluation)
add_subdirectory(apps)

if(POLARSCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(POLARSCAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(POLARSCAN_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

include(cmake/PolarscanPackage.cmake)
