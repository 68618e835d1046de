polarscan_add_test(test_common SOURCES test_scan_cloud.cpp DEPENDS polarscan::common polarscan::simulation)
