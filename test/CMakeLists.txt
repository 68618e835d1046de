include(GoogleTest)
find_package(GTest REQUIRED)
# One folder per library under test/, each with its own CMakeLists.txt using polarscan_add_test().
foreach(area common simulation registration filters io evaluation apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
