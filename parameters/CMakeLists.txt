# polarscan::parameters: the one table of PSM and restoration parameters (name, unit, default, range,
# setter) and its YAML form, used by the CLI flags, `--config`, `polarscan params` and the Python keywords.
find_package(yaml-cpp REQUIRED)
polarscan_add_library(parameters
  SOURCES src/parameter_table.cpp src/yaml_config.cpp
  DEPENDS polarscan::evaluation)
target_link_libraries(polarscan_parameters PRIVATE yaml-cpp)
