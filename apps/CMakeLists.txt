# The `polarscan` CLI: polarscan_main.cpp dispatches to the subcommands in commands/*.cpp,
# each of which registers itself with POLARSCAN_COMMAND.
file(GLOB POLARSCAN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(polarscan polarscan_main.cpp ${POLARSCAN_COMMAND_SOURCES})
target_include_directories(polarscan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(polarscan PRIVATE ${POLARSCAN_WARNINGS})
target_link_libraries(polarscan PRIVATE Boost::program_options)
foreach(lib common simulation registration filters io io_rosbag evaluation)
  if(TARGET polarscan::${lib})
    target_link_libraries(polarscan PRIVATE polarscan::${lib})
  endif()
endforeach()
install(TARGETS polarscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
