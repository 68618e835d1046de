#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers Pair, simulate(), the pair loaders, evaluate() and summarize(). */
void bindEvaluation(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
