polarscan_add_test(test_evaluation_method SOURCES test_method.cpp DEPENDS polarscan::evaluation)
polarscan_add_test(test_evaluation_metrics SOURCES test_metrics.cpp DEPENDS polarscan::evaluation)
polarscan_add_test(test_evaluation_runner SOURCES test_method_runner.cpp
  DEPENDS polarscan::evaluation polarscan::simulation)
if(TARGET polarscan::evaluation_datasets)
  polarscan_add_test(test_evaluation_datasets SOURCES test_datasets.cpp DEPENDS polarscan::evaluation_datasets)
endif()
