# A downstream project: uses an installed polarscan exactly as the README shows.
cmake_minimum_required(VERSION 3.16)
project(polarscan_consumer C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(polarscan REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE polarscan::robust polarscan::registration polarscan::filters polarscan::simulation)
