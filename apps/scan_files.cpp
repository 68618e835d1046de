#include "scan_files.h"

#include <cstdio>
#include <filesystem>

#include <polarscan/io/scan_pcd.h>

#include "cli_options.h"

namespace polarscan {
namespace apps {

ScanFile loadScanFile(const std::string& path, const std::string& what) {
  requireInputFile(path, what);
  ScanFile file;
  file.path = path;
  file.geometry = io::loadScanPCD(path, file.cloud);
  return file;
}

void savePolarScan(const std::string& path, const PolarScan& scan, bool binary) {
  saveLaserScan(path, io::toLaserScan(scan), binary);
}

void saveLaserScan(const std::string& path, const io::LaserScan& scan, bool binary) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  io::toPointCloud(scan, cloud);
  io::saveScanPCD(path, cloud, scan.geometry(), binary);
}

void makeOutputDirectory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir))
    throw UsageError("cannot create output directory '" + dir + "'" + (error ? ": " + error.message() : ""));
}

std::string numberedScanPath(const std::string& dir, const std::string& prefix, std::size_t index) {
  char number[32];
  std::snprintf(number, sizeof number, "%05zu", index);
  return (std::filesystem::path(dir) / (prefix + number + ".pcd")).string();
}

}  // namespace apps
}  // namespace polarscan
