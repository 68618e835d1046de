#pragma once

#include <cstddef>

#include <Eigen/Core>

namespace polarscan {

/** \brief Range [m] at which the ray from the sensor origin along the unit vector `direction` first
  * crosses the polyline vertices[0..count-1] (the nearest crossing, as a scanner would see it); false
  * when it does not cross. Segments parallel to the ray are ignored. */
bool intersectRayWithPolyline(const Eigen::Vector2d& direction, const Eigen::Vector2d* vertices, std::size_t count,
                              double& range);

}  // namespace polarscan
