#include <polarscan/io/keyframes.h>

#include <cmath>

namespace polarscan {
namespace io {

namespace {
/** \brief `to` expressed in the frame of `from`, heading wrapped to (-pi, pi]. */
Pose2D seenFrom(const Pose2D& from, const Pose2D& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(to.theta - from.theta, 2.0 * M_PI)};
}
}  // namespace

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
      keyframe.odometry_delta =
          has_previous_ && has_odometry_ ? seenFrom(previous_corrected_, last_odometry_) : Pose2D();
      previous_corrected_ = keyframe.corrected;
      has_previous_ = true;
      return true;
    }
  }
  return false;
}

}  // namespace io
}  // namespace polarscan
