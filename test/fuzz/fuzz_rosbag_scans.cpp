// ROS 1 bags: the LaserScans of a topic stream out, or the bag is a FormatError naming the file; a message
// that cannot be read is a FormatError too and the reader moves past it (polarscan eval skips it).
#include <pcl/point_types.h>
#include <rosbag/bag.h>

#include <polarscan/io/laser_scan.h>
#include <polarscan/io/rosbag_scans.h>

#include "fuzz_support.h"

using namespace polarscan;

// Every rosbag::Bag loads rosbag's encryptor plugin through class_loader, and unloads it with the last Bag:
// 120 ms per input. One Bag alive for the whole run keeps the library loaded (8 -> about 100 inputs/s).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static rosbag::Bag keeps_plugins_loaded;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".bag");
  // One bag open per input (each costs 5-7 ms under ASan: rosbag's LZ4 stream buffers). laserScanTopics()
  // is not called on its own: the reader lists the topics with the same code when "/scan" has no scans.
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
