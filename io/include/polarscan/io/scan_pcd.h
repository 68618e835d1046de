#pragma once

#include <string>

#include <pcl/point_cloud.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/io/format_error.h>

namespace polarscan {
namespace io {

/** \brief Writes a scan cloud as PCD with its bearing grid (the scan geometry) in the header.
  *
  * The file holds one point per beam in bearing order, NaN x, y, z for no return, width = N, height = 1.
  * The grid travels as a comment line right after PCL's first header line, which PCL's reader ignores:
  * `# polarscan angle_min=<rad> angle_increment=<rad> beams=<N>` (17 significant digits, so it reads back
  * bit-identically). See docs/file-formats.md.
  * \param path  output file; overwritten.
  * \param cloud one point per beam (size N), or a cloud whose invalid beams were dropped: each point is
  *              then put on its beam of `geometry` and the missing beams become NaN placeholders.
  * \param geometry the bearing grid; must be valid (ScanGeometry::validate()).
  * \param binary  false (default): ASCII ("nan" for no return); true: PCL's uncompressed binary format.
  * \throws ScanModelError when the geometry is invalid or a point is off the grid;
  *         FormatError when the file cannot be written.
  */
template <typename PointT>
void saveScanPCD(const std::string& path, const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry,
                 bool binary = false);

/** \brief Reads a PCD file (ASCII, binary or binary_compressed) as a scan cloud.
  *
  * On return `cloud` holds one point per beam (NaN placeholders for no return) and the returned geometry
  * has beam_count == cloud.size(). The geometry comes from the `# polarscan` header line when present,
  * otherwise it is inferred from the points (inferScanGeometry); a cloud whose invalid beams were
  * dropped is expanded onto the inferred grid.
  * \throws FormatError naming the file (and line) when it is missing, empty, not a PCD file, truncated,
  *         has a non-numeric ASCII value, has a malformed `# polarscan` line, has more points than that line's beams, or its points do not fit the scan
  *         model (too few valid points to infer a grid, bearings off the grid or out of order).
  */
template <typename PointT>
ScanGeometry loadScanPCD(const std::string& path, pcl::PointCloud<PointT>& cloud);

}  // namespace io
}  // namespace polarscan

#include <polarscan/io/impl/scan_pcd.hpp>
