// Writes the seed bags of fuzz_rosbag_scans: a few small sensor_msgs/LaserScan messages on /scan (plus
// an odometry-like topic that is not a LaserScan), uncompressed, LZ4- and BZ2-compressed.
#include <cmath>
#include <limits>
#include <string>

#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>

namespace {

void writeBag(const std::string& path, rosbag::compression::CompressionType compression) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(compression);
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::LaserScan scan;
    scan.header.stamp = ros::Time(100.0 + 0.1 * k);
    scan.header.frame_id = "laser";
    scan.angle_min = -1.5f;
    scan.angle_increment = 0.1f;
    scan.angle_max = scan.angle_min + 30 * scan.angle_increment;
    scan.range_min = 0.02f;
    scan.range_max = 5.6f;
    for (int i = 0; i <= 30; ++i) scan.ranges.push_back(i % 7 == 3 ? std::numeric_limits<float>::infinity()
                                                                     : 2.0f + 0.05f * std::sin(0.3f * i + k));
    bag.write("/scan", scan.header.stamp, scan);
    std_msgs::String note;
    note.data = "not a scan";
    bag.write("/note", scan.header.stamp, note);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string dir = argv[1];
  writeBag(dir + "/three_scans.bag", rosbag::compression::Uncompressed);
  writeBag(dir + "/three_scans_lz4.bag", rosbag::compression::LZ4);
  writeBag(dir + "/three_scans_bz2.bag", rosbag::compression::BZ2);
  return 0;
}
