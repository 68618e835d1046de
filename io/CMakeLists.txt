# polarscan::io: scan PCD files, LaserScan conversions, CARMEN logs (plain or gzip), Kümmerle relations,
# atomic output files.
polarscan_add_library(io
  SOURCES src/atomic_file.cpp src/format_error.cpp src/laser_scan.cpp src/scan_pcd.cpp src/carmen_log.cpp src/relations.cpp src/keyframes.cpp src/saturation.cpp
  DEPENDS polarscan::common pcl_io Boost::iostreams)

# polarscan::io_rosbag: sensor_msgs/LaserScan from ROS 1 bags (Debian's rosbag_storage, sensor_msgs).
# ROS headers stay private: users of rosbag_scans.h need none of them.
if(POLARSCAN_WITH_ROSBAG)
  polarscan_add_library(io_rosbag SOURCES src/rosbag_scans.cpp src/bag_record_layout.cpp DEPENDS polarscan::io)
  target_include_directories(polarscan_io_rosbag SYSTEM PRIVATE
    /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
    /usr/include/ament_index_cpp)
  target_link_libraries(polarscan_io_rosbag PRIVATE
    rosbag_storage roscpp_serialization rostime cpp_common console_bridge roslz4 bz2)
endif()

# Developer tool that extracted data/mit-csail/pairs (not installed).
add_executable(polarscan_extract_pairs tools/extract_relation_pairs.cpp)
target_link_libraries(polarscan_extract_pairs PRIVATE polarscan::io polarscan::simulation)
target_compile_options(polarscan_extract_pairs PRIVATE ${POLARSCAN_WARNINGS})
