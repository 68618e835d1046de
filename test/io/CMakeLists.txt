polarscan_add_test(test_io
  SOURCES test_atomic_file.cpp test_scan_pcd.cpp test_laser_scan.cpp test_carmen_log.cpp test_relations.cpp test_repo_pairs.cpp
  DEPENDS polarscan::io polarscan::simulation)
if(POLARSCAN_WITH_ROSBAG)
  polarscan_add_test(test_io_rosbag SOURCES test_rosbag_scans.cpp DEPENDS polarscan::io_rosbag polarscan::simulation)
endif()
