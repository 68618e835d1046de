// ROS 1 bags: the LaserScans of a topic stream out, or the bag is a FormatError naming the file; a message
// that cannot be read is a FormatError too and the reader moves past it (polarscan eval skips it).
#include <pcl/point_types.h>

#include <polarscan/io/laser_scan.h>
#include <polarscan/io/rosbag_scans.h>

#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".bag");
  try {
    io::laserScanTopics(path);
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
  }
  try {
    io::RosbagScanReader reader(path, "/scan");
    const std::size_t messages = reader.size();
    io::LaserScan scan;
    std::size_t calls = 0;
    for (bool more = true; more;) {
      POLARSCAN_FUZZ_CHECK(++calls <= messages + 1, "every call moves past one message");
      try {
        more = reader.next(scan);
      } catch (const io::FormatError& e) {
        POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
        continue;
      }
      if (!more) break;
      pcl::PointCloud<pcl::PointXYZ> cloud;
      try {
        io::toPointCloud(scan, cloud);
      } catch (const ScanModelError&) {  // the message's own grid may be invalid: eval skips the scan
        continue;
      }
      fuzz::checkBeamLayout(cloud, scan.ranges.size());
    }
  } catch (const io::FormatError& e) {
    POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
  }
  return 0;
}
