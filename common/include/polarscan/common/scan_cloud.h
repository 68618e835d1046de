#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <pcl/point_cloud.h>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {

/** \brief How a point cloud is read as a laser scan (the scan model).
  *
  * A scan cloud holds x, y of each return in the sensor frame (z ignored). The preferred layout is one
  * point per beam in bearing order with NaN for no return. Clouds whose invalid beams were dropped
  * (as ROS laser_geometry produces) are accepted too: each point's beam is recovered from atan2(y, x)
  * on the scan's regular grid.
  */
struct ScanCloudOptions {
  /** \brief Minimum number of finite points a scan must have; default 3, range >= 2. */
  std::size_t min_valid_points = 3;
  /** \brief How far a bearing may lie off its grid line [fraction of the increment]; default 0.25,
    * range (0, 0.5). */
  double grid_tolerance = 0.25;
  /** \brief Points closer to the sensor than this are no returns [m]; default 0.01 (below every scanning
    * laser's minimum range); range >= 0. Dust on the window or a reading below the sensor's range_min
    * lands a few millimetres from the origin, where its bearing says nothing about its beam. */
  double min_range = 0.01;
};

/** \brief Infers the bearing grid of a scan cloud.
  *
  * With one point per beam (the cloud holds NaN placeholders or its bearings are evenly spaced) the
  * grid has cloud.size() beams. Otherwise the increment is the smallest bearing step and every step must
  * be a whole multiple of it; the grid then spans the first to the last valid point.
  * \throws ScanModelError when bearings are not monotonic, not on a regular grid, or too few are valid.
  */
template <typename PointT>
ScanGeometry inferScanGeometry(const pcl::PointCloud<PointT>& cloud,
                               const ScanCloudOptions& options = ScanCloudOptions());

/** \brief Converts a scan cloud to ranges on `geometry` (NaN where no point falls on a beam).
  * \throws ScanModelError when a point's bearing is off the grid, two points share a beam,
  *         bearings are not monotonic, or fewer than options.min_valid_points are valid.
  */
template <typename PointT>
PolarScan toPolarScan(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                      const ScanCloudOptions& options = ScanCloudOptions());

/** \brief toPolarScan on the inferred grid. */
template <typename PointT>
PolarScan toPolarScan(const pcl::PointCloud<PointT>& cloud,
                      const ScanCloudOptions& options = ScanCloudOptions());

/** \brief Writes one point per beam (NaN x, y, z for no return), width = N, height = 1, is_dense = false.
  * Fields other than x, y, z are value-initialised.
  */
template <typename PointT>
void fromPolarScan(const PolarScan& scan, pcl::PointCloud<PointT>& cloud);

/** \brief The x, y [m] of a cloud's points in order, NaN where a point is not finite or lies beyond
  * `max_range` [m] (a break in the scan's polyline). */
template <typename PointT>
std::vector<Eigen::Vector2d> planarPoints(const pcl::PointCloud<PointT>& cloud,
                                          double max_range = std::numeric_limits<double>::infinity());

}  // namespace polarscan

#include <polarscan/common/impl/scan_cloud.hpp>
