#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers read_carmen (CarmenReader), read_pcds (PcdReader) and read_bag (BagReader). */
void bindReaders(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
