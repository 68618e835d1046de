#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers read_carmen (CarmenReader) and read_bag (BagReader). */
void bindReaders(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
