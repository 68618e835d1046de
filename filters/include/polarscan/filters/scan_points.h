#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {

/** \brief Cartesian points of a scan, one per beam in bearing order [m, sensor frame]; NaN for no return. */
using ScanPoints = std::vector<Eigen::Vector2d>;

/** \brief Unit vectors (cos, sin) of every bearing of a grid. */
void bearingDirections(const ScanGeometry& geometry, ScanPoints& directions);

/** \brief Converts the ranges of `scan` to Cartesian points (reuses the capacity of `points`). */
void toScanPoints(const PolarScan& scan, ScanPoints& points);

/** \brief toScanPoints with the bearingDirections() of the scan's grid precomputed. */
void toScanPoints(const PolarScan& scan, const ScanPoints& directions, ScanPoints& points);

/** \brief True when the point holds a return (finite coordinates). */
inline bool isReturn(const Eigen::Vector2d& p) { return p.allFinite(); }

}  // namespace polarscan
