#include <polarscan/io/keyframes.h>

namespace polarscan {
namespace io {

KeyframeReader::KeyframeReader(const std::string& path, const CarmenLogOptions& options) : reader_(path, options) {}

bool KeyframeReader::next(Keyframe& keyframe) {
  while (reader_.next(record_)) {
    if (record_.type == CarmenMessage::kOdom) {
      last_odometry_ = record_.odom;
      has_odometry_ = true;
    } else if (record_.type == CarmenMessage::kFlaser) {
      keyframe.scan = record_;
      keyframe.corrected = record_.laser;
      keyframe.odometry = has_odometry_ ? last_odometry_ : record_.laser;
      keyframe.has_odometry = has_odometry_;
      return true;
    }
  }
  return false;
}

}  // namespace io
}  // namespace polarscan
