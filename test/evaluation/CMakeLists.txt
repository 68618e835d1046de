polarscan_add_test(test_evaluation_method SOURCES test_method.cpp DEPENDS polarscan::evaluation)
polarscan_add_test(test_evaluation_metrics SOURCES test_metrics.cpp DEPENDS polarscan::evaluation)
polarscan_add_test(test_evaluation_runner SOURCES test_method_runner.cpp
  DEPENDS polarscan::evaluation polarscan::simulation)
if(TARGET polarscan::evaluation_datasets)
  polarscan_add_test(test_evaluation_datasets SOURCES test_datasets.cpp DEPENDS polarscan::evaluation_datasets)
  # Floors on the real recordings of ../shared/data (required under POLARSCAN_REQUIRE_SHARED_DATA=1).
  polarscan_add_test(test_evaluation_real_data SOURCES test_real_data_floors.cpp DEPENDS polarscan::evaluation_datasets)
endif()
# The README's claims on a seeded simulated set (runs PSM, the robust pipeline and PCL's ICP on 120 pairs).
polarscan_add_test(test_evaluation_system_claims SOURCES test_system_claims.cpp
  DEPENDS polarscan::evaluation polarscan::simulation)
