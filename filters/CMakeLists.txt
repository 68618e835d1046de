polarscan_add_library(filters
  SOURCES
    src/scan_points.cpp
    src/segmentation.cpp
    src/curvature_function.cpp
    src/restoration_targets.cpp
    src/target_size_bounds.cpp
    src/interpolation.cpp
    src/bearing_resampling.cpp
    src/restoration_diagnostics.cpp
    src/scan_restorer.cpp
    src/scan_restoration.cpp
  DEPENDS polarscan::common pcl_common pcl_filters Eigen3::Eigen)
