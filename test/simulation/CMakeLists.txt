polarscan_add_test(test_simulation
  SOURCES
    test_ray_caster.cpp
    test_scene_family.cpp
    test_pair_generator.cpp
    test_truth_table.cpp
  DEPENDS polarscan::simulation)
