#pragma once
// Tests that read ../shared/data: they skip with a message where it is absent, except when
// POLARSCAN_REQUIRE_SHARED_DATA=1 (set by .ci/run, where the data is always there), when they fail.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace polarscan {
namespace test {

/** \brief True when the tests must fail rather than skip on missing shared data. */
inline bool sharedDataRequired() {
  const char* v = std::getenv("POLARSCAN_REQUIRE_SHARED_DATA");
  return v != nullptr && std::string(v) == "1";
}

}  // namespace test
}  // namespace polarscan

/** \brief Skips the test (or fails it under POLARSCAN_REQUIRE_SHARED_DATA=1) when `path` does not exist. */
#define POLARSCAN_REQUIRE_SHARED_FILE(path)                                                        \
  do {                                                                                             \
    if (!std::filesystem::exists(path)) {                                                          \
      if (::polarscan::test::sharedDataRequired()) FAIL() << "shared data absent: " << (path);     \
      GTEST_SKIP() << "shared data absent: " << (path);                                            \
    }                                                                                              \
  } while (false)
