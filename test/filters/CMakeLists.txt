polarscan_add_test(test_filters
  SOURCES test_restoration_components.cpp test_scan_restoration.cpp
  DEPENDS polarscan::filters polarscan::simulation)
