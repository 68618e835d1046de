polarscan_add_library(simulation
  SOURCES src/ray_caster.cpp
  DEPENDS polarscan::common)
