#pragma once

#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include <polarscan/registration/scan_cloud_reader.h>

namespace polarscan {

template <typename PointT>
bool ScanCloudReader<PointT>::readOnGrid(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                                         PolarScan& out) {
  if (!geometry.isValid() || cloud.size() != geometry.beam_count) return false;
  beams_.build(geometry);
  const ScanCloudOptions options;
  const float tolerance = static_cast<float>(std::sin(options.grid_tolerance * geometry.angle_increment));
  out.geometry = geometry;
  out.ranges.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float x = cloud[i].x, y = cloud[i].y;
    const float r = std::sqrt(x * x + y * y);
    if (!std::isfinite(r) || !(r >= static_cast<float>(options.min_range)) || r <= 0.0f) {
      out.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const float along = x * beams_.cos[i] + y * beams_.sin[i];
    const float across = y * beams_.cos[i] - x * beams_.sin[i];
    if (!(along > 0.0f) || std::abs(across) > tolerance * r) return false;
    out.ranges[i] = r;
  }
  return true;
}

template <typename PointT>
void ScanCloudReader<PointT>::read(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                                   PolarScan& out, const char* what) {
  if (!what) return readUnnamed(cloud, geometry, out);
  try {
    readUnnamed(cloud, geometry, out);
  } catch (const std::exception& e) {
    throw ScanModelError(std::string(what) + ": " + e.what());
  }
}

template <typename PointT>
void ScanCloudReader<PointT>::readUnnamed(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                                          PolarScan& out) {
  ScanCloudOptions options;
  options.min_valid_points = 0;  // too few valid readings is the matcher's failure, not a model error
  if (geometry.beam_count > 0) {
    if (!readOnGrid(cloud, geometry, out)) out = toPolarScan(cloud, geometry, options);
    return;
  }
  if (readOnGrid(cloud, inferred_, out)) return;
  options.min_valid_points = 3;  // a grid needs a few points to be inferred
  inferred_ = inferScanGeometry(cloud, options);
  if (!readOnGrid(cloud, inferred_, out)) out = toPolarScan(cloud, inferred_, options);
}

}  // namespace polarscan
