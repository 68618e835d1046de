#pragma once

#include <limits>
#include <vector>

#include <pcl/point_cloud.h>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {
namespace io {

/** \brief Plain ranges of one planar laser scan, as in ROS sensor_msgs/LaserScan.
  *
  * Beam i has bearing angle_min + i * angle_increment. A range is a return when it is finite and
  * range_min <= r < range_max (laser_geometry's test); anything else (inf, NaN, out of range) is "no return".
  */
struct LaserScan {
  /** \brief Bearing of beam 0 [rad]; default 0, any finite value. */
  double angle_min = 0.0;
  /** \brief Angle between beams [rad]; default 0 (unset), must be > 0 to convert. */
  double angle_increment = 0.0;
  /** \brief Shortest valid range [m]; default 0, range >= 0. */
  float range_min = 0.0f;
  /** \brief Ranges at or beyond this are no return [m]; default +inf, range > range_min. */
  float range_max = std::numeric_limits<float>::infinity();
  /** \brief One range per beam [m]. */
  std::vector<float> ranges;
  /** \brief Acquisition time [s] (ROS header stamp or CARMEN ipc timestamp); default 0. */
  double timestamp = 0.0;

  /** \brief The bearing grid (beam_count = ranges.size()). */
  ScanGeometry geometry() const;
  /** \brief True when range r is a return: finite and range_min <= r < range_max. */
  bool isReturn(float r) const;
};

/** \brief The scan in polar form: no-return beams become NaN. \throws ScanModelError on an invalid grid. */
PolarScan toPolarScan(const LaserScan& scan);

/** \brief A LaserScan of a polar scan (NaN ranges stay NaN).
  * \param range_min [m], default 0; \param range_max [m], default +inf; \param timestamp [s], default 0. */
LaserScan toLaserScan(const PolarScan& scan, float range_min = 0.0f,
                      float range_max = std::numeric_limits<float>::infinity(), double timestamp = 0.0);

/** \brief Projects a scan to a cloud like ROS laser_geometry's projectLaser: x = r cos(angle_min + i inc),
  * y = r sin(angle_min + i inc), z = 0 (in double, stored as float), but keeping one point per beam:
  * a no-return beam is a NaN placeholder (width = N, height = 1, is_dense = false).
  * \throws ScanModelError on an invalid grid. */
template <typename PointT>
void toPointCloud(const LaserScan& scan, pcl::PointCloud<PointT>& cloud);

/** \brief Ranges of a scan cloud on `geometry` (dropped beams are recovered from their bearing; missing
  * beams are NaN). \param range_min [m], default 0; \param range_max [m], default +inf.
  * \throws ScanModelError when the cloud does not fit the grid (see toPolarScan in scan_cloud.h). */
template <typename PointT>
LaserScan toLaserScan(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, float range_min = 0.0f,
                      float range_max = std::numeric_limits<float>::infinity());

/** \brief toLaserScan on the grid inferred from the cloud (inferScanGeometry). */
template <typename PointT>
LaserScan toLaserScan(const pcl::PointCloud<PointT>& cloud);

}  // namespace io
}  // namespace polarscan

#include <polarscan/io/impl/laser_scan.hpp>
