# The SLAM library: pose graph, odometry and loop closures on simulated loops, the bundled MIT CSAIL extract
# and the shared logs; trajectory, metrics and map files.
polarscan_add_test(test_slam
  SOURCES test_pose_graph.cpp test_slam_loop.cpp test_slam_files.cpp test_slam_real_data.cpp
  DEPENDS polarscan::slam polarscan::slam_io polarscan::simulation ZLIB::ZLIB)
