polarscan_add_test(test_filters
  SOURCES test_restoration_components.cpp
  DEPENDS polarscan::filters polarscan::simulation)
