# The `polarscan` CLI: polarscan_main.cpp dispatches to the subcommands in commands/*.cpp,
# each of which registers itself with POLARSCAN_COMMAND. The other sources are helpers the subcommands
# share: option parsing, JSON and SVG output, scan files and the ranges-text reader.
file(GLOB POLARSCAN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(polarscan polarscan_main.cpp cli_options.cpp matcher_options.cpp json_writer.cpp svg_writer.cpp scan_files.cpp progress_bar.cpp trajectory_eval.cpp
  ranges_text.cpp ${POLARSCAN_COMMAND_SOURCES})
target_include_directories(polarscan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(polarscan PRIVATE ${POLARSCAN_WARNINGS})
target_link_libraries(polarscan PRIVATE Boost::program_options Eigen3::Eigen)
foreach(lib common simulation registration filters robust io io_rosbag evaluation evaluation_datasets slam slam_io parameters slam_parameters)
  if(TARGET polarscan::${lib})
    target_link_libraries(polarscan PRIVATE polarscan::${lib})
  endif()
endforeach()
# `convert --bag` exists only when the ROS bag reader was built.
if(TARGET polarscan::io_rosbag)
  target_compile_definitions(polarscan PRIVATE POLARSCAN_WITH_ROSBAG=1)
endif()
install(TARGETS polarscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
