// CARMEN logs, plain or gzip (detected from the content as the reader does): every message either parses
// into a record whose scan fits its grid, or is a FormatError naming the file; the reader goes on after a
// bad line, and ends after a read error.
#include <polarscan/io/carmen_log.h>
#include <polarscan/io/laser_scan.h>

#include <pcl/point_types.h>

#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeInputFile(data, size, ".clf");
  try {
    io::CarmenLogReader reader(path);
    io::CarmenRecord record;
    std::size_t errors = 0;
    for (bool more = true; more;) {
      try {
        more = reader.next(record);
      } catch (const io::FormatError& e) {
        POLARSCAN_FUZZ_CHECK(e.file() == path, "the error names the file");
        POLARSCAN_FUZZ_CHECK(++errors <= size + 1, "the reader moves on after a bad line");
        continue;
      }
      if (!more || !record.hasScan()) continue;
      POLARSCAN_FUZZ_CHECK(record.scan.ranges.size() >= 2, "a scan has at least 2 readings");
      pcl::PointCloud<pcl::PointXYZ> cloud;
      try {
        io::toPointCloud(record.scan, cloud);  // ROBOTLASER1 carries its own grid, which may be invalid
      } catch (const ScanModelError&) {
        POLARSCAN_FUZZ_CHECK(record.type == io::CarmenMessage::kRobotLaser1, "FLASER grids are always valid");
        continue;
      }
      fuzz::checkBeamLayout(cloud, record.scan.ranges.size());
    }
  } catch (const io::FormatError&) {  // empty file
  }
  return 0;
}
