#include <polarscan/io/rosbag_scans.h>

#include <algorithm>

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
    msg = d.it->instantiate<sensor_msgs::LaserScan>();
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
