#pragma once

#include <cmath>
#include <exception>
#include <limits>

#include <pcl/console/print.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restoration.h>

namespace polarscan {

template <typename PointT>
void ScanRestoration<PointT>::applyFilter(PointCloud& output) {
  failure_.clear();
  try {
    restore(output);
  } catch (const std::exception& e) {  // ScanModelError from the cloud, std::invalid_argument from a parameter
    failure_ = e.what();
    PCL_ERROR("[pcl::%s::applyFilter] %s\n", filter_name_.c_str(), failure_.c_str());
    output.clear();
    output.width = output.height = 0;
    output.header = input_->header;
  }
}

template <typename PointT>
void ScanRestoration<PointT>::restore(PointCloud& output) {
  const PointCloud& in = *input_;
  ScanCloudOptions options;
  ScanGeometry geometry = geometry_;
  if (!has_geometry_) {
    std::size_t returns = 0;
    for (const PointT& p : in.points) returns += (std::isfinite(p.x) && std::isfinite(p.y)) ? 1 : 0;
    if (returns < options.min_valid_points) {  // nothing to restore, and no grid to infer
      output = in;
      restorer_.passThrough("fewer than 3 returns and no scan geometry set: passed through unchanged");
      return;
    }
    geometry = inferScanGeometry(in, options);
  }
  options.min_valid_points = 0;
  scan_ = toPolarScan(in, geometry, options);
  const ScanPoints& restored = restorer_.restore(scan_);

  const std::size_t n = geometry.beam_count;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  output.header = in.header;
  output.sensor_origin_ = in.sensor_origin_;
  output.sensor_orientation_ = in.sensor_orientation_;
  output.resize(n);
  output.width = static_cast<std::uint32_t>(n);
  output.height = 1;
  output.is_dense = false;
  PointT blank{};
  blank.x = blank.y = blank.z = nan;
  for (std::size_t i = 0; i < n; ++i) output[i] = blank;
  // Each input return goes back to its beam (as toPolarScan placed it), keeping its other fields. When
  // the cloud already holds one point per beam with returns exactly where the scan has them, toPolarScan's
  // monotonic, one-per-beam placement makes point i beam i.
  const auto isPointReturn = [](const PointT& p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  bool one_per_beam = in.size() == n;
  for (std::size_t i = 0; one_per_beam && i < n; ++i)
    one_per_beam = isPointReturn(in[i]) == isReturn(restored[i]);
  if (one_per_beam) {
    for (std::size_t i = 0; i < n; ++i)
      if (isPointReturn(in[i])) output[i] = in[i];
  } else {
    const double window_start = geometry.angle_min - 0.5 * geometry.angle_increment;
    for (const PointT& p : in.points) {
      if (!isPointReturn(p)) continue;
      double bearing = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x));
      bearing -= 2.0 * M_PI * std::floor((bearing - window_start) / (2.0 * M_PI));
      const long beam = geometry.beamIndex(bearing);
      if (beam >= 0) output[static_cast<std::size_t>(beam)] = p;
    }
  }
  const std::vector<std::uint8_t>& is_restored = restorer_.getDiagnostics().restored;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_restored[i]) continue;  // other beams keep their input point bit for bit
    output[i].x = static_cast<float>(restored[i].x());
    output[i].y = static_cast<float>(restored[i].y());
  }
}

}  // namespace polarscan

#define POLARSCAN_INSTANTIATE_ScanRestoration(T) template class polarscan::ScanRestoration<T>;
