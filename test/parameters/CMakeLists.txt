polarscan_add_test(test_parameters SOURCES test_parameters.cpp DEPENDS polarscan::parameters)
polarscan_add_test(test_slam_options SOURCES test_slam_options.cpp DEPENDS polarscan::slam_parameters)
