#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/slam/pose2.h>
#include <polarscan/slam/scan_frame.h>
#include <polarscan/slam/scan_matcher.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of the keyframe odometry (one struct per stage: the matcher has its own). */
struct OdometryConfig {
  /** \brief The matcher of every scan against the current keyframe. */
  ScanMatcherConfig matcher;
  /** \brief A scan farther than this from the current keyframe becomes the next keyframe [m]; default 0.3;
    * range > 0 (0.2 to 0.5 change the MIT CSAIL relation errors by under 0.1 cm, docs/slam.md). */
  double keyframe_distance = 0.3;
  /** \brief ... or turned by more than this [rad]; default 10 deg; range > 0. */
  double keyframe_angle = 10.0 * M_PI / 180.0;
  /** \brief A match that ends farther than this from the motion prior fails and the prior stands [m];
    * default 0.5; range > 0 (PSM's motion bound). */
  double max_correction_translation = 0.5;
  /** \brief The same for the rotation [rad]; default 20 deg; range > 0. */
  double max_correction_rotation = 20.0 * M_PI / 180.0;
  /** \brief Smallest translation standard deviation of a keyframe edge [m]: added in quadrature to PSM's
    * covariance, which only sees the range noise; default 0.01; range >= 0. */
  double min_sigma_translation = 0.01;
  /** \brief The same for the rotation [rad]; default 0.25 deg; range >= 0. */
  double min_sigma_rotation = 0.25 * M_PI / 180.0;
  /** \brief Uncertainty of the motion prior when a match fails, per metre travelled [m/m] and per radian
    * turned [rad/rad], plus the floors above; default 0.1 and 0.1; range > 0. */
  double prior_sigma_per_metre = 0.1;
  double prior_sigma_per_radian = 0.1;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief A keyframe: its scan and its current pose estimate in the world (map) frame. */
struct Keyframe {
  std::size_t scan_index = 0;  ///< index of its scan in the sequence
  double timestamp = 0.0;      ///< [s]
  PolarScan scan;
  Pose2 pose = Pose2::Zero();  ///< [m, m, rad], world frame
};

/** \brief A relative pose measurement between two keyframes (an odometry edge or a loop closure). */
struct PoseConstraint {
  std::size_t from = 0;  ///< reference keyframe
  std::size_t to = 0;    ///< current keyframe
  Pose2 relative = Pose2::Zero();  ///< pose of `to` in the frame of `from` [m, m, rad]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< [m^2, rad^2]
  bool matched = false;  ///< false: the motion prior (the match failed)
};

/** \brief Where one scan of the sequence is: relative to the keyframe it was matched against. */
struct TrackedScan {
  double timestamp = 0.0;  ///< [s]
  std::size_t keyframe = 0;  ///< index into keyframes()
  Pose2 relative = Pose2::Zero();  ///< its pose in that keyframe's frame [m, m, rad]
  bool matched = false;  ///< the match converged (false: the motion prior stands)
};

/** \brief Keyframe odometry: each scan is matched against the current keyframe (whose preprocessing PSM
  * keeps cached) from a motion prior, the log's odometry where it has one and else constant velocity; a
  * scan farther than keyframe_distance or keyframe_angle from the keyframe, or whose match failed, becomes
  * the next keyframe, linked to the previous by a PoseConstraint carrying PSM's covariance.
  *
  * The first scan is at `origin` (the origin unless set: e.g. the log's first pose). Keyframe poses may be
  * corrected from outside (setKeyframePoses, after a pose graph optimisation); tracking continues from them.
  */
class KeyframeOdometry {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit KeyframeOdometry(const OdometryConfig& config = OdometryConfig());

  /** \brief Pose of the first scan [m, m, rad]; default 0. Only before the first add(). */
  void setOrigin(const Pose2& origin) { origin_ = origin; }

  /** \brief Tracks one scan. \return true when it became a keyframe (then the last constraint is new).
    * \throws std::invalid_argument for a scan whose grid PSM cannot use (first keyframe only). */
  bool add(const ScanFrame& frame);

  const std::vector<Keyframe>& keyframes() const { return keyframes_; }
  const std::vector<PoseConstraint>& constraints() const { return constraints_; }
  const std::vector<TrackedScan>& scans() const { return scans_; }
  /** \brief World pose of scan `i` from its keyframe's current pose. */
  Pose2 scanPose(std::size_t i) const { return compose(keyframes_[scans_[i].keyframe].pose, scans_[i].relative); }
  /** \brief World poses of all scans. */
  std::vector<Pose2> trajectory() const;
  /** \brief Replaces the keyframe poses (same count), e.g. by a pose graph's. */
  void setKeyframePoses(const std::vector<Pose2>& poses);
  /** \brief Matches that did not converge so far. */
  std::size_t failedMatches() const { return failed_; }
  const OdometryConfig& getConfig() const { return config_; }

 private:
  Pose2 motionPrior(const ScanFrame& frame) const;
  Eigen::Matrix3d priorCovariance(const Pose2& motion) const;
  Eigen::Matrix3d edgeCovariance(const Eigen::Matrix3d& match) const;

  OdometryConfig config_;
  ScanMatcher matcher_;
  Pose2 origin_ = Pose2::Zero();
  std::vector<Keyframe> keyframes_;
  std::vector<PoseConstraint> constraints_;
  std::vector<TrackedScan> scans_;
  std::optional<Pose2> last_odometry_;
  std::size_t failed_ = 0;
};

}  // namespace slam
}  // namespace polarscan
