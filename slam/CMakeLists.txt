# polarscan::slam: keyframe odometry, loop closures and a Ceres pose graph, occupancy grids (issue 9).
# Above registration and robust; reads no files (nothing below imports it).
find_package(Ceres REQUIRED)
polarscan_add_library(slam
  SOURCES
    src/scan_matcher.cpp
    src/keyframe_odometry.cpp
    src/pose_graph.cpp
    src/loop_closure.cpp
    src/slam.cpp
    src/occupancy_grid.cpp
    src/scan_deskew.cpp
    src/map_consistency.cpp
    src/wide_basin.cpp
    src/noise_scale.cpp
    src/timestamps.cpp
  DEPENDS polarscan::robust polarscan::correlative polarscan::pointline polarscan::registration Eigen3::Eigen)
target_link_libraries(polarscan_slam PRIVATE Ceres::ceres)

# polarscan::slam_io: the file side of SLAM, above io and evaluation: scans from CARMEN logs, Radish keyframe
# logs and ROS bags, trajectory files (TSV, TUM), trajectory metrics against relations or reference poses,
# and map files (PGM + map_server YAML, PNG).
find_package(ZLIB REQUIRED)
polarscan_add_library(slam_io
  SOURCES src/logged_scans.cpp src/trajectory.cpp src/trajectory_metrics.cpp src/map_files.cpp
  DEPENDS polarscan::slam polarscan::io polarscan::evaluation)
target_link_libraries(polarscan_slam_io PRIVATE ZLIB::ZLIB)
if(TARGET polarscan::io_rosbag)
  target_link_libraries(polarscan_slam_io PRIVATE polarscan::io_rosbag)
  target_compile_definitions(polarscan_slam_io PRIVATE POLARSCAN_SLAM_HAS_ROSBAG=1)
endif()
