# polarscan::pointline: the lines of one scan, and PointToLineRefinement (the +refine methods) on simulated
# rooms and a corridor.
polarscan_add_test(test_pointline SOURCES test_point_to_line_refinement.cpp
  DEPENDS polarscan::pointline polarscan::simulation pcl_registration)
