#pragma once

#include <string>

#include <polarscan/parameters/parameter_table.h>

namespace polarscan {
namespace parameters {

/** \brief The message of the exception of type E that `f` throws, or "" when it throws none. */
template <typename E = ParameterError, typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace parameters
}  // namespace polarscan
