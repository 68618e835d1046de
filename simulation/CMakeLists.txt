polarscan_add_library(simulation
  SOURCES
    src/ray_caster.cpp
    src/portable_random.cpp
    src/scene_family.cpp
    src/dynamic_scene.cpp
    src/indoor_layout.cpp
    src/pair_generator.cpp
    src/truth_table.cpp
  DEPENDS polarscan::common)
