polarscan_add_test(test_registration_stages SOURCES test_psm_stages.cpp
  DEPENDS polarscan::registration polarscan::simulation)
polarscan_add_test(test_registration_matching SOURCES test_psm_matching.cpp
  DEPENDS polarscan::registration polarscan::simulation)
# The only TU that instantiates pcl::IterativeClosestPoint (slow to compile).
polarscan_add_test(test_registration_icp SOURCES test_psm_vs_icp.cpp
  DEPENDS polarscan::registration polarscan::simulation pcl_registration pcl_search pcl_kdtree)
# Eigen inside PCL ICP trips GCC 12 -Warray-bounds false positives (system headers, not our code).
target_compile_options(test_registration_icp PRIVATE -Wno-array-bounds)
polarscan_add_test(test_registration_consistency SOURCES test_psm_consistency.cpp
  DEPENDS polarscan::registration polarscan::simulation)
