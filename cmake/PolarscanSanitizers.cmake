# Sanitizer and fuzzing builds (docs/reliability.md). Included before the libraries so that every target
# is instrumented.
#   POLARSCAN_SANITIZERS="address,undefined"  ASan + UBSan on everything (scripts/sanitize.sh), or "thread"
#   POLARSCAN_BUILD_FUZZERS=ON                 the libFuzzer harnesses of test/fuzz (clang only); adds
#                                              coverage instrumentation and defaults the sanitizers to
#                                              address,undefined
set(POLARSCAN_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list for every target (e.g. address,undefined or thread); empty: none")
option(POLARSCAN_BUILD_FUZZERS "Build the libFuzzer harnesses of test/fuzz (needs clang)" OFF)

if(POLARSCAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLARSCAN_BUILD_FUZZERS needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(POLARSCAN_SANITIZERS STREQUAL "")
    set(POLARSCAN_SANITIZERS "address,undefined" CACHE STRING "" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(NOT POLARSCAN_SANITIZERS STREQUAL "")
  # A UBSan report is an error (a test or fuzz failure), not a line in the log.
  add_compile_options(-fsanitize=${POLARSCAN_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${POLARSCAN_SANITIZERS})
endif()
