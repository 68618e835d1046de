#include <polarscan/slam/keyframe_odometry.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

namespace {
void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("odometry ") + name + " = " + std::to_string(value) + " must be > 0");
}
void requireNonNegative(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("odometry ") + name + " = " + std::to_string(value) + " must be >= 0");
}

ScanMatcherConfig boundedMatcher(const OdometryConfig& config) {
  ScanMatcherConfig m = config.matcher;
  m.psm.matching.max_motion_translation = config.max_correction_translation;
  m.psm.matching.max_motion_rotation = config.max_correction_rotation;
  return m;
}
}  // namespace

void OdometryConfig::validate() const {
  requirePositive(keyframe_distance, "keyframe_distance");
  requirePositive(keyframe_angle, "keyframe_angle");
  requirePositive(max_correction_translation, "max_correction_translation");
  requirePositive(max_correction_rotation, "max_correction_rotation");
  requireNonNegative(min_sigma_translation, "min_sigma_translation");
  requireNonNegative(min_sigma_rotation, "min_sigma_rotation");
  requirePositive(prior_sigma_per_metre, "prior_sigma_per_metre");
  requirePositive(prior_sigma_per_radian, "prior_sigma_per_radian");
}

KeyframeOdometry::KeyframeOdometry(const OdometryConfig& config)
    : config_((config.validate(), config)), matcher_(boundedMatcher(config)) {}

Pose2 KeyframeOdometry::motionPrior(const ScanFrame& frame) const {
  const std::size_t n = scans_.size();
  const Pose2 last = scanPose(n - 1);
  if (frame.odometry && last_odometry_) return compose(last, between(*last_odometry_, *frame.odometry));
  if (n < 2) return last;
  // Constant velocity: the last motion, scaled to this scan's time step.
  const double dt_last = scans_[n - 1].timestamp - scans_[n - 2].timestamp;
  const double dt = frame.timestamp - scans_[n - 1].timestamp;
  const double scale = dt_last > 0.0 && dt >= 0.0 ? std::min(dt / dt_last, 3.0) : 1.0;
  return compose(last, scale * between(scanPose(n - 2), last));
}

Eigen::Matrix3d KeyframeOdometry::edgeCovariance(const Eigen::Matrix3d& match) const {
  const double t = config_.min_sigma_translation, r = config_.min_sigma_rotation;
  return match + Eigen::Vector3d(t * t, t * t, r * r).asDiagonal().toDenseMatrix();
}

Eigen::Matrix3d KeyframeOdometry::priorCovariance(const Pose2& motion) const {
  const double t = config_.prior_sigma_per_metre * motion.head<2>().norm() +
                   config_.prior_sigma_per_radian * std::abs(motion.z());
  const double r = config_.prior_sigma_per_radian * std::abs(motion.z()) + 0.1 * config_.prior_sigma_per_metre *
                                                                               motion.head<2>().norm();
  return edgeCovariance(Eigen::Vector3d(t * t, t * t, r * r).asDiagonal());
}

bool KeyframeOdometry::add(const ScanFrame& frame) {
  if (keyframes_.empty()) {
    matcher_.setReference(frame.scan);
    keyframes_.push_back({0, frame.timestamp, frame.scan, origin_});
    scans_.push_back({frame.timestamp, 0, Pose2::Zero(), true});
    last_odometry_ = frame.odometry;
    return true;
  }
  const std::size_t k = keyframes_.size() - 1;
  const Keyframe& keyframe = keyframes_[k];
  const Pose2 guess = between(keyframe.pose, motionPrior(frame));
  const ScanMatch m = matcher_.match(frame.scan, guess);
  if (!m.converged) ++failed_;
  const Pose2 relative = m.converged ? m.pose : guess;
  scans_.push_back({frame.timestamp, k, relative, m.converged});
  last_odometry_ = frame.odometry;
  const bool far = relative.head<2>().norm() > config_.keyframe_distance || std::abs(relative.z()) > config_.keyframe_angle;
  if (!far && m.converged) return false;
  // A new keyframe: this scan, linked to the previous keyframe by the match (or by the prior).
  const Eigen::Matrix3d covariance = m.converged ? edgeCovariance(m.covariance) : priorCovariance(relative);
  constraints_.push_back({k, k + 1, relative, covariance, m.converged});
  keyframes_.push_back({scans_.size() - 1, frame.timestamp, frame.scan, compose(keyframe.pose, relative)});
  scans_.back().keyframe = k + 1;
  scans_.back().relative = Pose2::Zero();
  matcher_.setReference(frame.scan);
  return true;
}

std::vector<Pose2> KeyframeOdometry::trajectory() const {
  std::vector<Pose2> poses(scans_.size());
  for (std::size_t i = 0; i < scans_.size(); ++i) poses[i] = scanPose(i);
  return poses;
}

void KeyframeOdometry::setKeyframePoses(const std::vector<Pose2>& poses) {
  if (poses.size() != keyframes_.size())
    throw std::invalid_argument("setKeyframePoses: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(keyframes_.size()) + " keyframes");
  for (std::size_t k = 0; k < poses.size(); ++k) keyframes_[k].pose = poses[k];
}

}  // namespace slam
}  // namespace polarscan
