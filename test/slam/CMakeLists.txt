# The SLAM library: pose graph, odometry and loop closures on simulated loops, the bundled MIT CSAIL extract
# and the shared logs; trajectory, metrics and map files.
polarscan_add_test(test_slam
  SOURCES test_pose_graph.cpp test_slam_loop.cpp test_slam_files.cpp test_slam_real_data.cpp test_scan_refinement.cpp
    test_map_consistency.cpp test_keyframe_odometry.cpp test_slam_building.cpp test_noise_scale.cpp
    test_loop_closure.cpp
  DEPENDS polarscan::slam polarscan::slam_io polarscan::simulation ZLIB::ZLIB)
# The CLI commands on the bundled data (the binary's path comes in as POLARSCAN_CLI).
polarscan_add_test(test_slam_cli SOURCES test_slam_cli.cpp DEPENDS polarscan::slam_io ZLIB::ZLIB)
target_compile_definitions(test_slam_cli PRIVATE POLARSCAN_CLI="$<TARGET_FILE:polarscan>")
add_dependencies(test_slam_cli polarscan)
