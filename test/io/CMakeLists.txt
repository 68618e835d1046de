polarscan_add_test(test_io
  SOURCES test_atomic_file.cpp test_scan_pcd.cpp test_laser_scan.cpp test_carmen_log.cpp test_saturation.cpp test_relations.cpp test_repo_pairs.cpp
  DEPENDS polarscan::io polarscan::simulation)
if(POLARSCAN_WITH_ROSBAG)
  polarscan_add_test(test_io_rosbag SOURCES test_rosbag_scans.cpp DEPENDS polarscan::io_rosbag polarscan::simulation)
  # The test writes compressed bags with rosbag itself.
  target_include_directories(test_io_rosbag SYSTEM PRIVATE
    /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
    /usr/include/ament_index_cpp)
  target_link_libraries(test_io_rosbag PRIVATE rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
endif()
