#pragma once

#include <cmath>
#include <limits>
#include <sstream>

#include <polarscan/common/scan_cloud.h>

namespace polarscan {
namespace detail {

/** \brief Bearings of the finite points of a cloud, unwrapped to increase continuously. */
struct CloudBearings {
  std::vector<std::size_t> index;  ///< position of each finite point in the cloud
  std::vector<double> bearing;     ///< its bearing [rad], unwrapped
  std::vector<float> range;        ///< its range [m]
  bool has_placeholders = false;   ///< the cloud holds non-finite points (one point per beam)
};

template <typename PointT>
CloudBearings collectBearings(const pcl::PointCloud<PointT>& cloud, double min_range) {
  CloudBearings out;
  out.index.reserve(cloud.size());
  out.bearing.reserve(cloud.size());
  out.range.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      out.has_placeholders = true;
      continue;
    }
    const double r = std::hypot(static_cast<double>(p.x), static_cast<double>(p.y));
    if (!(r > 0.0) || r < min_range) {  // at or next to the sensor origin: no bearing, no return
      out.has_placeholders = true;
      continue;
    }
    double b = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x));
    if (!out.bearing.empty()) {
      const double prev = out.bearing.back();
      while (b <= prev - M_PI) b += 2.0 * M_PI;
      while (b > prev + M_PI) b -= 2.0 * M_PI;
    }
    out.index.push_back(i);
    out.bearing.push_back(b);
    out.range.push_back(static_cast<float>(r));
  }
  return out;
}

void requireMonotonic(const CloudBearings& b);
void requireEnoughPoints(std::size_t valid, std::size_t required);
ScanGeometry fitGrid(const std::vector<double>& beam, const std::vector<double>& bearing,
                     std::size_t beam_count, double tolerance);
ScanGeometry inferGrid(const CloudBearings& b, std::size_t cloud_size, double tolerance);

}  // namespace detail

template <typename PointT>
ScanGeometry inferScanGeometry(const pcl::PointCloud<PointT>& cloud, const ScanCloudOptions& options) {
  const detail::CloudBearings b = detail::collectBearings(cloud, options.min_range);
  detail::requireEnoughPoints(b.bearing.size(), std::max<std::size_t>(options.min_valid_points, 2));
  detail::requireMonotonic(b);
  return detail::inferGrid(b, cloud.size(), options.grid_tolerance);
}

template <typename PointT>
PolarScan toPolarScan(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                      const ScanCloudOptions& options) {
  geometry.validate();
  const detail::CloudBearings b = detail::collectBearings(cloud, options.min_range);
  detail::requireEnoughPoints(b.bearing.size(), options.min_valid_points);
  PolarScan scan;
  scan.geometry = geometry;
  scan.ranges.assign(geometry.beam_count, std::numeric_limits<float>::quiet_NaN());
  long previous_beam = -1;
  for (std::size_t k = 0; k < b.bearing.size(); ++k) {
    // Wrap into [angle_min - inc/2, angle_min - inc/2 + 2 pi) before snapping to the grid.
    const double lo = geometry.angle_min - 0.5 * geometry.angle_increment;
    double bearing = b.bearing[k];
    bearing = lo + std::fmod(std::fmod(bearing - lo, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
    const double t = (bearing - geometry.angle_min) / geometry.angle_increment;
    const long beam = std::lround(t);
    const auto where = [&] {  // built only for an error message: a stream per point is slow
      std::ostringstream s;
      s << "point " << b.index[k] << " (bearing " << b.bearing[k] * 180.0 / M_PI << " deg)";
      return s.str();
    };
    if (beam < 0 || beam >= static_cast<long>(geometry.beam_count))
      throw ScanModelError(where() + " lies outside the scan's field of view");
    if (std::abs(t - static_cast<double>(beam)) > options.grid_tolerance)
      throw ScanModelError(where() + " is not on the scan's regular bearing grid (off by " +
                           std::to_string(std::abs(t - beam)) + " increments)");
    if (beam <= previous_beam)
      throw ScanModelError(where() + (beam == previous_beam ? " falls on the same beam as the point before it"
                                                                : " breaks the bearing order"));
    previous_beam = beam;
    scan.ranges[static_cast<std::size_t>(beam)] = b.range[k];
  }
  return scan;
}

template <typename PointT>
PolarScan toPolarScan(const pcl::PointCloud<PointT>& cloud, const ScanCloudOptions& options) {
  return toPolarScan(cloud, inferScanGeometry(cloud, options), options);
}

template <typename PointT>
void fromPolarScan(const PolarScan& scan, pcl::PointCloud<PointT>& cloud) {
  const std::size_t n = scan.geometry.beam_count;
  if (scan.ranges.size() != n)
    throw ScanModelError("PolarScan has " + std::to_string(scan.ranges.size()) + " ranges for " +
                         std::to_string(n) + " beams");
  cloud.clear();
  cloud.resize(n);
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    PointT p{};
    const float r = scan.ranges[i];
    if (std::isfinite(r) && r > 0.0f) {
      const double a = scan.geometry.bearing(i);
      p.x = static_cast<float>(r * std::cos(a));
      p.y = static_cast<float>(r * std::sin(a));
      p.z = 0.0f;
    } else {
      p.x = p.y = p.z = nan;
    }
    cloud[i] = p;
  }
}

template <typename PointT>
std::vector<Eigen::Vector2d> planarPoints(const pcl::PointCloud<PointT>& cloud, double max_range) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(cloud.size());
  for (const PointT& p : cloud.points) {
    const Eigen::Vector2d q(p.x, p.y);
    points.push_back(q.allFinite() && q.norm() <= max_range ? q : Eigen::Vector2d::Constant(std::nan("")));
  }
  return points;
}

}  // namespace polarscan
