# polarscan::robust: the pipeline above matching and restoration (cross-scan detection of what moved,
# removal or restoration, rematch). Depends on filters and registration; nothing below imports it.
polarscan_add_library(robust
  SOURCES
    src/moved_returns.cpp
    src/robust_scan_matching.cpp
  DEPENDS polarscan::filters polarscan::registration pcl_registration pcl_filters pcl_common Eigen3::Eigen)
