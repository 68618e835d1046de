// Scan PCD files: polarscan's own header check, then PCL's reader, then the scan model. Either a scan cloud
// of one point per beam on a valid grid, or a FormatError naming the file; never a crash inside PCL.
#include <polarscan/io/scan_pcd.h>

#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);  // PCL_ERROR per input
  (void)quiet;
  const std::string& path = fuzz::writeInputFile(data, size, ".pcd");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  try {
    const ScanGeometry geometry = io::loadScanPCD(path, cloud);
    POLARSCAN_FUZZ_CHECK(geometry.isValid(), "a valid grid");
    fuzz::checkBeamLayout(cloud, geometry.beam_count);
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
  }
  return 0;
}
