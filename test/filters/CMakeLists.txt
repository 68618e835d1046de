polarscan_add_test(test_filters
  SOURCES test_restoration_components.cpp test_scan_restoration.cpp test_restoration_accuracy.cpp
  DEPENDS polarscan::filters polarscan::simulation)
# The only test TU instantiating PCL's ICP (~12 s, 1 GB to compile).
polarscan_add_test(test_filters_icp
  SOURCES test_restoration_icp.cpp
  DEPENDS polarscan::filters polarscan::simulation pcl_registration pcl_search pcl_kdtree)
polarscan_add_test(test_filters_psm
  SOURCES test_restoration_psm.cpp
  DEPENDS polarscan::filters polarscan::registration polarscan::simulation)
