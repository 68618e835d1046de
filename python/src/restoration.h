#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers restore() and RestorationDiagnostics. */
void bindRestoration(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
