#include <polarscan/io/rosbag_scans.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include "bag_record_layout.h"

namespace polarscan {
namespace io {

namespace {
const char kLaserScanType[] = "sensor_msgs/LaserScan";

void openBag(rosbag::Bag& bag, const std::string& path) {
  requireBagRecordLayout(path);  // rosbag_storage trusts the sizes it reads
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw FormatError(path, 0, std::string("not a readable ROS 1 bag (") + e.what() + ")");
  }
}

/** \brief Checks the serialised sensor_msgs/LaserScan in `bytes` against its own length before ROS
  * deserialises it: ROS sizes each float array from its stated count before checking the bytes are there (a
  * fuzz finding: a count of 10^9 ranges in a 2 KB message allocated and cleared 4 GB, a timeout).
  * \return what is wrong, empty when the layout holds. */
std::string laserScanLayoutError(const std::vector<std::uint8_t>& bytes) {
  std::size_t at = 0;
  const auto count = [&](std::size_t element_size) -> bool {  // a u32 count, then that many elements
    std::uint32_t n = 0;
    if (bytes.size() - at < 4) return false;
    std::memcpy(&n, bytes.data() + at, 4);
    at += 4;
    if ((bytes.size() - at) / element_size < n) return false;
    at += static_cast<std::size_t>(n) * element_size;
    return true;
  };
  constexpr std::size_t kSeqAndStamp = 12, kSevenFloats = 28;
  if (bytes.size() < kSeqAndStamp) return "a LaserScan message of " + std::to_string(bytes.size()) + " bytes";
  at = kSeqAndStamp;
  if (!count(1)) return "a LaserScan frame_id longer than its message";
  if (bytes.size() - at < kSevenFloats) return "a LaserScan message cut short before its ranges";
  at += kSevenFloats;
  if (!count(4)) return "a LaserScan stating more ranges than its message holds";
  if (!count(4)) return "a LaserScan stating more intensities than its message holds";
  return at == bytes.size() ? std::string() : "a LaserScan message with " + std::to_string(bytes.size() - at) +
                                                  " bytes after its intensities";
}

std::vector<std::string> scanTopics(const rosbag::Bag& bag) {
  std::vector<std::string> topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections())
    if (c->datatype == kLaserScanType && std::find(topics.begin(), topics.end(), c->topic) == topics.end())
      topics.push_back(c->topic);
  return topics;
}
}  // namespace

struct RosbagScanReader::Impl {
  std::string path;
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
};

RosbagScanReader::RosbagScanReader(const std::string& path, const std::string& topic) : impl_(new Impl) {
  impl_->path = path;
  openBag(impl_->bag, path);
  try {
    impl_->view.reset(new rosbag::View(impl_->bag, [&topic](const rosbag::ConnectionInfo* c) {
      return c->topic == topic && c->datatype == kLaserScanType;
    }));
    if (impl_->view->size() == 0) {
      std::string known;
      for (const std::string& t : scanTopics(impl_->bag)) known += (known.empty() ? "" : ", ") + t;
      throw FormatError(path, 0, "no sensor_msgs/LaserScan message on topic '" + topic + "' (LaserScan topics: " +
                                     (known.empty() ? "none" : known) + ")");
    }
    impl_->it = impl_->view->begin();
  } catch (const rosbag::BagException& e) {
    throw FormatError(path, 0, std::string("cannot read bag index (") + e.what() + ")");
  }
}

RosbagScanReader::~RosbagScanReader() = default;
RosbagScanReader::RosbagScanReader(RosbagScanReader&&) noexcept = default;
RosbagScanReader& RosbagScanReader::operator=(RosbagScanReader&&) noexcept = default;

bool RosbagScanReader::next(LaserScan& scan) {
  Impl& d = *impl_;
  if (d.it == d.view->end()) return false;
  sensor_msgs::LaserScan::ConstPtr msg;
  std::string topic;
  std::string error;
  try {
    topic = d.it->getTopic();
    if (d.it->size() > kMaxBagChunkBytes) {  // a message lies in one chunk
      error = "a message of " + std::to_string(d.it->size()) + " bytes, more than a chunk may hold";
    } else if (d.it->getMD5Sum() == ros::message_traits::MD5Sum<sensor_msgs::LaserScan>::value()) {
      std::vector<std::uint8_t> bytes(d.it->size());
      ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
      d.it->write(out);
      error = laserScanLayoutError(bytes);
      if (error.empty()) {
        auto scan_msg = boost::make_shared<sensor_msgs::LaserScan>();
        ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
        ros::serialization::deserialize(in, *scan_msg);
        msg = scan_msg;
      }
    }
  } catch (const std::exception& e) {
    error = std::string("cannot read LaserScan message (") + e.what() + ")";
  }
  // Past the message before any error is thrown, so a caller that skips bad messages goes on.
  try {
    ++d.it;
  } catch (const std::exception& e) {
    d.it = d.view->end();
    if (error.empty()) error = std::string("cannot read the next message (") + e.what() + ")";
  }
  if (!error.empty()) throw FormatError(d.path, 0, error);
  if (!msg) throw FormatError(d.path, 0, "message on '" + topic + "' is not a sensor_msgs/LaserScan");
  scan.angle_min = msg->angle_min;
  scan.angle_increment = msg->angle_increment;
  scan.range_min = msg->range_min;
  scan.range_max = msg->range_max;
  scan.ranges = msg->ranges;
  scan.timestamp = msg->header.stamp.toSec();
  return true;
}

std::size_t RosbagScanReader::size() const { return impl_->view->size(); }

std::vector<std::string> laserScanTopics(const std::string& path) {
  rosbag::Bag bag;
  openBag(bag, path);
  try {
    return scanTopics(bag);
  } catch (const rosbag::BagException& e) {
    throw FormatError(path, 0, std::string("cannot read bag index (") + e.what() + ")");
  }
}

}  // namespace io
}  // namespace polarscan
