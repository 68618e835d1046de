polarscan_add_test(test_parameters SOURCES test_parameters.cpp DEPENDS polarscan::parameters)
