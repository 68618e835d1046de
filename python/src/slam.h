#pragma once

#include <pybind11/pybind11.h>

namespace polarscan {
namespace python {

/** \brief Registers Slam, OccupancyGrid, LoopClosure, odometry and slam_log. */
void bindSlam(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
