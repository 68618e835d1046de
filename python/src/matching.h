#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers MatchResult, Matcher, PolarScanMatcher and RobustMatcher. */
void bindMatching(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
