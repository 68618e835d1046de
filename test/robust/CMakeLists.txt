polarscan_add_test(test_robust
  SOURCES test_moved_returns.cpp
  DEPENDS polarscan::robust polarscan::simulation)
# Instantiates PCL's ICP (~12 s, 1 GB to compile): the pipeline in front of ICP.
polarscan_add_test(test_robust_matching
  SOURCES test_robust_matching.cpp
  DEPENDS polarscan::robust polarscan::simulation pcl_registration pcl_search pcl_kdtree)
# One matcher per thread on a shared target (ThreadSanitizer build in scripts/sanitize.sh).
find_package(Threads REQUIRED)
polarscan_add_test(test_concurrent_matching
  SOURCES test_concurrent_matching.cpp
  DEPENDS polarscan::robust polarscan::simulation Threads::Threads)
