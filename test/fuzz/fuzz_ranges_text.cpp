// Ranges text (`polarscan convert` input): every scan has the header's grid and the first scan's beam
// count, one point per beam once projected; or a FormatError naming the file. Reading stops at the first
// error, as convert does.
#include <pcl/point_types.h>

#include <polarscan/io/laser_scan.h>

#include "fuzz_support.h"
#include "ranges_text.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".ranges");
  try {
    apps::RangesTextReader reader(path);
    io::LaserScan scan;
    std::size_t beams = 0, scans = 0;
    while (reader.next(scan)) {
      POLARSCAN_FUZZ_CHECK(++scans <= size, "no scan without a line");
      if (beams == 0) beams = scan.ranges.size();
      POLARSCAN_FUZZ_CHECK(scan.ranges.size() == beams, "every scan has the first one's beams");
      pcl::PointCloud<pcl::PointXYZ> cloud;
      io::toPointCloud(scan, cloud);
      fuzz::checkBeamLayout(cloud, beams);
    }
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
  } catch (const ScanModelError&) {
    POLARSCAN_FUZZ_CHECK(false, "the reader validates the grid: a scan it returns converts");
  }
  return 0;
}
