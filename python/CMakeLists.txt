# `import polarscan`: pybind11 bindings of the whole library, above everything else (nothing imports them).
# Built into build/python (PYTHONPATH=build/python python3 -c 'import polarscan'); `cmake --install` puts
# the module into the interpreter's site-packages (POLARSCAN_PYTHON_INSTALL_DIR). NO_EXTRAS: no LTO (CI time).
pybind11_add_module(polarscan_python MODULE NO_EXTRAS
  src/polarscan_module.cpp src/scan.cpp src/keyword_parameters.cpp src/matching.cpp src/restoration.cpp
  src/readers.cpp src/evaluation.cpp src/slam.cpp)
set_target_properties(polarscan_python PROPERTIES OUTPUT_NAME polarscan LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(polarscan_python PRIVATE ${POLARSCAN_WARNINGS})
# Link order matters for SLAM bit for bit with the CLI: registration's reassociating sources (psm_*_step.cpp,
# psm_covariance.cpp, -fassociative-math) emit weak Eigen instantiations (the 3x3 LDLT) that the slam sources
# instantiate too. The linker keeps the copy of the first object it loads; the CLI loads registration's before
# slam's, so registration precedes the slam libraries here as well (python/tests/test_slam.py checks the result).
target_link_libraries(polarscan_python PRIVATE polarscan::parameters polarscan::evaluation_datasets polarscan::evaluation
  polarscan::registration polarscan::slam_parameters polarscan::slam_io polarscan::io polarscan::simulation Python3::NumPy)
# What it was built for, for the import's message when NumPy is missing.
target_compile_definitions(polarscan_python PRIVATE POLARSCAN_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
  POLARSCAN_PYTHON_VERSION="${Python3_VERSION}" POLARSCAN_NUMPY_VERSION="${Python3_NumPy_VERSION}")
if(TARGET polarscan::io_rosbag)
  target_link_libraries(polarscan_python PRIVATE polarscan::io_rosbag)
  target_compile_definitions(polarscan_python PRIVATE POLARSCAN_WITH_ROSBAG=1)
endif()

# The interpreter's site-packages, relative to the install prefix when it lies inside it (so that
# `cmake --install build --prefix P` relocates it).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH _site_relative ${CMAKE_INSTALL_PREFIX} ${_site})
if(NOT _site_relative MATCHES "^\\.\\.")
  set(_site ${_site_relative})
endif()
set(POLARSCAN_PYTHON_INSTALL_DIR ${_site} CACHE STRING "Where `cmake --install` puts the polarscan Python module")
install(TARGETS polarscan_python LIBRARY DESTINATION ${POLARSCAN_PYTHON_INSTALL_DIR})

if(POLARSCAN_BUILD_TESTS)
  # pytest under ctest, with Debian's interpreter and the module from the build tree.
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};POLARSCAN_BUILD_DIR=${PROJECT_BINARY_DIR};POLARSCAN_CLI=$<TARGET_FILE:polarscan>;POLARSCAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};POLARSCAN_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data;MPLBACKEND=Agg")
endif()
