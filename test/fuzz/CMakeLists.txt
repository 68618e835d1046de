# libFuzzer harnesses (docs/reliability.md): one per reader and per algorithm. Built only with
# -DPOLARSCAN_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh runs them. Seeds: corpus/<harness>/ (small
# files from data/ and hand-written edge cases) plus, for bags, seeds generated at build time.
set(POLARSCAN_FUZZ_SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(polarscan_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${POLARSCAN_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

polarscan_add_fuzzer(fuzz_carmen_log SOURCES fuzz_carmen_log.cpp DEPENDS polarscan::io)
polarscan_add_fuzzer(fuzz_carmen_gzip SOURCES fuzz_carmen_gzip.cpp DEPENDS polarscan::io Boost::iostreams)
polarscan_add_fuzzer(fuzz_scan_pcd SOURCES fuzz_scan_pcd.cpp DEPENDS polarscan::io)
polarscan_add_fuzzer(fuzz_ranges_text SOURCES fuzz_ranges_text.cpp ${PROJECT_SOURCE_DIR}/apps/ranges_text.cpp
                     DEPENDS polarscan::io)
target_include_directories(fuzz_ranges_text PRIVATE ${PROJECT_SOURCE_DIR}/apps)
polarscan_add_fuzzer(fuzz_relations SOURCES fuzz_relations.cpp DEPENDS polarscan::io)
polarscan_add_fuzzer(fuzz_keyframes SOURCES fuzz_keyframes.cpp DEPENDS polarscan::evaluation_datasets)
polarscan_add_fuzzer(fuzz_scan_restoration SOURCES fuzz_scan_restoration.cpp DEPENDS polarscan::filters)
polarscan_add_fuzzer(fuzz_polar_scan_matching SOURCES fuzz_polar_scan_matching.cpp DEPENDS polarscan::registration)
polarscan_add_fuzzer(fuzz_robust_scan_matching SOURCES fuzz_robust_scan_matching.cpp DEPENDS polarscan::robust)
polarscan_add_fuzzer(fuzz_method_runner SOURCES fuzz_method_runner.cpp DEPENDS polarscan::evaluation)

if(TARGET polarscan::io_rosbag)
  # Both use rosbag_storage directly: the seed writer, and the harness to keep rosbag's plugin loaded.
  polarscan_add_fuzzer(fuzz_rosbag_scans SOURCES fuzz_rosbag_scans.cpp DEPENDS polarscan::io_rosbag)
  # Seed bags written with rosbag's own writer at build time (into the build tree, not committed).
  add_executable(make_rosbag_seeds make_rosbag_seeds.cpp)
  foreach(target fuzz_rosbag_scans make_rosbag_seeds)
    target_include_directories(${target} SYSTEM PRIVATE
      /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
      /usr/include/ament_index_cpp)
    target_link_libraries(${target} PRIVATE rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  endforeach()
  set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/corpus/rosbag_scans)
  add_custom_command(OUTPUT ${seed_dir}/three_scans.bag
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${seed_dir}
                     COMMAND make_rosbag_seeds ${seed_dir}
                     DEPENDS make_rosbag_seeds)
  add_custom_target(fuzz_rosbag_seeds ALL DEPENDS ${seed_dir}/three_scans.bag)
endif()
