include(GoogleTest)
find_package(GTest REQUIRED)
# One folder per library under test/, each with its own CMakeLists.txt using polarscan_add_test().
foreach(area common simulation registration filters robust correlative pointline io evaluation slam parameters apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The exported CMake package: install, then build and run a downstream project against it.
add_test(NAME package_consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
         -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
