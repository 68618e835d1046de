# The correlative scan matcher: exactness of the branch and bound, the wide basin on a simulated room.
polarscan_add_test(test_correlative SOURCES test_correlative_scan_matcher.cpp
  DEPENDS polarscan::correlative polarscan::simulation pcl_registration)
