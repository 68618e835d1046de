# polarscan_add_library(NAME SOURCES ... DEPENDS ...)
# Declares library polarscan_<NAME> with alias polarscan::<NAME>, its public include dir
# <NAME>/include, our warning flags and install rules. DEPENDS are public link dependencies.
set(POLARSCAN_EXPORTED_TARGETS "" CACHE INTERNAL "")

function(polarscan_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target polarscan_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(polarscan::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME polarscan_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  target_compile_options(${target} PRIVATE ${POLARSCAN_WARNINGS})
  install(TARGETS ${target} EXPORT polarscanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# polarscan_add_test(NAME SOURCES ... DEPENDS ...): a GoogleTest executable registered with ctest.
# Tests find the repository's data/ through POLARSCAN_DATA_DIR and ../shared/data through
# POLARSCAN_SHARED_DATA_DIR (they skip with a message when the latter is absent).
function(polarscan_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${POLARSCAN_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    POLARSCAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    POLARSCAN_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
