#pragma once

#include <memory>
#include <string>
#include <vector>

#include <polarscan/io/format_error.h>
#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace io {

/** \brief Streams the sensor_msgs/LaserScan messages of one topic of a ROS 1 bag (target polarscan::io_rosbag).
  *
  * Messages are deserialised one at a time in bag time order; ROS headers stay out of this header.
  * \code
  * polarscan::io::RosbagScanReader reader("demo.bag", "/scan");
  * polarscan::io::LaserScan scan;
  * while (reader.next(scan)) use(scan);
  * \endcode
  */
class RosbagScanReader {
 public:
  /** \throws FormatError when the bag cannot be opened, or `topic` holds no sensor_msgs/LaserScan
    *         (the message lists the bag's LaserScan topics). */
  RosbagScanReader(const std::string& path, const std::string& topic);
  ~RosbagScanReader();
  RosbagScanReader(RosbagScanReader&&) noexcept;
  RosbagScanReader& operator=(RosbagScanReader&&) noexcept;

  /** \brief Reads the next scan: ranges as recorded (inf/NaN/out of range = no return),
    * timestamp = header stamp [s]. \return false after the last message. */
  bool next(LaserScan& scan);
  /** \brief Number of LaserScan messages on the topic. */
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/** \brief The topics of a bag whose type is sensor_msgs/LaserScan. \throws FormatError when it cannot be opened. */
std::vector<std::string> laserScanTopics(const std::string& path);

}  // namespace io
}  // namespace polarscan
