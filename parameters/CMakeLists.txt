# polarscan::parameters: the one table of PSM and restoration parameters (name, unit, default, range,
# setter) and its YAML form, used by the CLI flags, `--config`, `polarscan params` and the Python keywords.
find_package(yaml-cpp REQUIRED)
polarscan_add_library(parameters
  SOURCES src/parameter_table.cpp src/yaml_config.cpp
  DEPENDS polarscan::evaluation)
target_link_libraries(polarscan_parameters PRIVATE yaml-cpp)

# polarscan::slam_parameters: the options of `polarscan odometry` and `polarscan slam` (keyframe distance, odometry
# noise, scan timing, ...) and how they and the table's matcher parameters make a SLAM run's config: one mapping
# for the CLI flags and the Python keywords. Above slam; only the CLI and the Python module use it.
polarscan_add_library(slam_parameters
  SOURCES src/slam_options.cpp
  DEPENDS polarscan::parameters polarscan::slam)
