#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {

/** \brief Cartesian points of a scan, one per beam in bearing order [m, sensor frame]; NaN for no return. */
using ScanPoints = std::vector<Eigen::Vector2d>;

/** \brief Converts the ranges of `scan` to Cartesian points (reuses the capacity of `points`). */
void toScanPoints(const PolarScan& scan, ScanPoints& points);

/** \brief True when the point holds a return (finite coordinates). */
inline bool isReturn(const Eigen::Vector2d& p) { return p.allFinite(); }

}  // namespace polarscan
