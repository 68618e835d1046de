#pragma once

#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace apps {

/** \brief A scan read from a PCD file: one point per beam (NaN for no return) and its bearing grid. */
struct ScanFile {
  std::string path;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ScanGeometry geometry;
};

/** \brief Reads a scan PCD; `what` names the argument in errors (e.g. "REF").
  * \throws UsageError when the file is missing; io::FormatError / ScanModelError when it is malformed. */
ScanFile loadScanFile(const std::string& path, const std::string& what);

/** \brief Writes a polar scan as a scan PCD (ASCII, or binary when `binary`). \throws io::FormatError. */
void savePolarScan(const std::string& path, const PolarScan& scan, bool binary);

/** \brief Writes plain ranges as a scan PCD (no-return beams become NaN points). \throws io::FormatError. */
void saveLaserScan(const std::string& path, const io::LaserScan& scan, bool binary);

/** \brief Creates directory `dir` (and its parents) if needed. \throws UsageError naming it on failure. */
void makeOutputDirectory(const std::string& dir);

/** \brief "<dir>/<prefix><index, 5 digits>.pcd", e.g. out/scan_00042.pcd. */
std::string numberedScanPath(const std::string& dir, const std::string& prefix, std::size_t index);

}  // namespace apps
}  // namespace polarscan
