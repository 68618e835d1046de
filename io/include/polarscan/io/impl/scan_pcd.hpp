#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <pcl/io/pcd_io.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/io/atomic_file.h>
#include <polarscan/io/scan_pcd.h>

namespace polarscan {
namespace io {
namespace detail {

/** \brief The geometry of a `# polarscan` header line, if the file has one.
  * \throws FormatError when the file cannot be read, is empty, or the line is malformed. */
std::optional<ScanGeometry> readScanPCDGeometry(const std::string& path);

/** \brief Inserts the `# polarscan` line after the first header line of the PCD file PCL wrote to
  * `temporary`, then renames it to `path` (atomic: see atomic_file.h). The temporary file is removed on
  * failure. \throws FormatError naming `path`. */
void finishScanPCD(const std::string& temporary, const std::string& path, const ScanGeometry& geometry);

/** \brief Puts each point of a cloud on its beam of `geometry`, NaN placeholders elsewhere.
  * \throws ScanModelError when a point is off the grid or two share a beam. */
template <typename PointT>
void placeOnBeams(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, pcl::PointCloud<PointT>& out) {
  ScanCloudOptions options;
  options.min_valid_points = 0;
  // toPolarScan validates the bearings and fills the beams in cloud order, in increasing beams; the k-th
  // point it takes as a return (finite, at least options.min_range from the sensor: the same test as here)
  // therefore belongs to the k-th beam it gave a range, NaN marking the others (a range may be inf). A
  // point closer than min_range counted here but not there made this loop run past the beams (a fuzz
  // finding: ASan heap-buffer-overflow).
  const PolarScan polar = ::polarscan::toPolarScan(cloud, geometry, options);
  PointT placeholder{};
  placeholder.x = placeholder.y = placeholder.z = std::numeric_limits<float>::quiet_NaN();
  out.clear();
  out.resize(geometry.beam_count, placeholder);
  std::size_t beam = 0;
  for (const PointT& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double r = std::hypot(static_cast<double>(p.x), static_cast<double>(p.y));
    if (!(r > 0.0) || r < options.min_range) continue;
    while (std::isnan(polar.ranges[beam])) ++beam;
    out[beam++] = p;
  }
  out.width = static_cast<std::uint32_t>(geometry.beam_count);
  out.height = 1;
  out.is_dense = false;
}

}  // namespace detail

template <typename PointT>
void saveScanPCD(const std::string& path, const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                 bool binary) {
  geometry.validate();
  pcl::PointCloud<PointT> per_beam;
  if (cloud.size() == geometry.beam_count) {
    per_beam = cloud;
    per_beam.width = static_cast<std::uint32_t>(cloud.size());
    per_beam.height = 1;
    per_beam.is_dense = false;
  } else {
    detail::placeOnBeams(cloud, geometry, per_beam);
  }
  // Written to a temporary file and renamed into place: a failed write leaves no partial PCD at `path`.
  const std::string temporary = temporaryPathFor(path);
  pcl::PCDWriter writer;
  int rc = -1;
  std::string reason;
  try {
    // 9 significant digits make every float read back bit-identically.
    rc = binary ? writer.writeBinary(temporary, per_beam) : writer.writeASCII(temporary, per_beam, 9);
  } catch (const pcl::IOException& e) {
    reason = std::string(" (") + e.detailedMessage() + ")";
  }
  if (rc != 0) {
    std::remove(temporary.c_str());
    throw FormatError(path, 0, "cannot write PCD file" + reason);
  }
  detail::finishScanPCD(temporary, path, geometry);
}

template <typename PointT>
ScanGeometry loadScanPCD(const std::string& path, pcl::PointCloud<PointT>& cloud) {
  const std::optional<ScanGeometry> stored = detail::readScanPCDGeometry(path);
  pcl::PointCloud<PointT> raw;
  int rc = -1;
  try {
    rc = pcl::io::loadPCDFile(path, raw);
  } catch (const pcl::IOException& e) {
    throw FormatError(path, 0, std::string("not a readable PCD file (") + e.detailedMessage() + ")");
  } catch (const std::exception& e) {  // PCL's reader lets others through too (std::out_of_range)
    throw FormatError(path, 0, std::string("not a readable PCD file (PCL's reader: ") + e.what() + ")");
  }
  if (rc != 0) throw FormatError(path, 0, "not a readable PCD file (PCL's reader failed)");
  try {
    const ScanGeometry geometry = stored ? *stored : inferScanGeometry(raw);
    if (raw.size() > geometry.beam_count)
      throw ScanModelError("the file has " + std::to_string(raw.size()) + " points for " +
                           std::to_string(geometry.beam_count) + " beams");
    if (raw.size() == geometry.beam_count) {
      cloud = std::move(raw);
      cloud.width = static_cast<std::uint32_t>(cloud.size());
      cloud.height = 1;
      cloud.is_dense = false;
    } else {
      detail::placeOnBeams(raw, geometry, cloud);
    }
    return geometry;
  } catch (const FormatError&) {
    throw;
  } catch (const ScanModelError& e) {
    throw FormatError(path, 0, e.what());
  }
}

}  // namespace io
}  // namespace polarscan
