#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <polarscan/pointline/local_map.h>
#include <polarscan/slam/noise_scale.h>
#include <polarscan/slam/pose2.h>
#include <polarscan/slam/scan_deskew.h>
#include <polarscan/slam/scan_frame.h>
#include <polarscan/slam/scan_matcher.h>
#include <polarscan/pointline/scan_refinement.h>
#include <polarscan/slam/wide_basin.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of the keyframe odometry (one struct per stage: the matcher has its own). */
struct OdometryConfig {
  /** \brief The matcher of every scan against the current keyframe. */
  ScanMatcherConfig matcher;
  /** \brief The correlative search against the last keyframes that PSM starts from. */
  WideBasinConfig wide_basin;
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
  /** \brief Wheel odometry noise model, per scan-to-keyframe motion: translation standard deviation
    * odometry_sigma_translation + odometry_sigma_per_metre * distance [m], rotation standard deviation
    * odometry_sigma_rotation + odometry_sigma_per_radian * |turn| [rad]. Used to fuse the odometry with the
    * match (fuse_odometry) and for the edge when a match fails. Defaults 0.005 m, 0.02 m/m, 1 deg, 0.1 rad/rad;
    * ranges > 0 (docs/slam.md: the MIT CSAIL relation errors for other values). */
  double odometry_sigma_translation = 0.005;
  double odometry_sigma_per_metre = 0.02;
  double odometry_sigma_rotation = 1.0 * M_PI / 180.0;
  double odometry_sigma_per_radian = 0.1;
  /** \brief Fuse the log's odometry since the keyframe with each match (the information-weighted mean of the
    * two estimates) where both agree within odometry_gate; default true. Without odometry, or where they
    * disagree (wheel slip, a stalled odometry), the match stands alone. */
  bool fuse_odometry = true;
  /** \brief Squared Mahalanobis distance between the match and the odometry under the sum of their
    * covariances up to which they are fused [chi^2, 3 dof]; default 11.34 (p = 0.01); range > 0. */
  double odometry_gate = 11.34;
  /** \brief Consensus against a wrong match: a converged match whose translation lies farther than this from
    * the log's odometry and from the constant-velocity prior is outvoted by the two (a crowd walking with
    * the robot, a featureless corridor), and the odometry stands; where it agrees with either it stands (a
    * stalled or slipping odometry) [squared Mahalanobis distance of the translations under the sum of the
    * two covariances, chi^2, 2 dof]; default 5.99 (p = 0.05: of 3 to 30 it is best on the Radish logs and
    * leaves MIT CSAIL within 0.01 cm, docs/slam.md); range > 0; infinity: never. */
  double match_outlier_gate = 5.99;
  /** \brief Uncertainty of the constant-velocity prior when a match fails and there is no odometry, per
    * metre travelled [m/m] and per radian turned [rad/rad]; default 0.1 and 0.1; range > 0. */
  double prior_sigma_per_metre = 0.1;
  double prior_sigma_per_radian = 0.1;
  /** \brief The odometry's and the constant-velocity prior's noise models are scaled online to their errors
    * against the converged matches (NoiseScale, one per prior): the fusion, the wide basin's window and a failed
    * match's edge use the scaled model; the outlier vote (match_outlier_gate) keeps the
    * configured one, for the rare large errors a median does not see. */
  NoiseScaleConfig noise_scale;
  /** \brief When the odometry prior and the constant-velocity prior differ by more than this, both are
    * matched from and the match with the smaller mean residual is kept (wheel odometry that stalls and then
    * jumps: MIT CSAIL repeats one pose for five scans during a 70 deg turn) [m]; default 0.1; range > 0. */
  double prior_disagreement_translation = 0.1;
  /** \brief The same for the rotation [rad]; default 5 deg; range > 0. */
  double prior_disagreement_rotation = 5.0 * M_PI / 180.0;

  /** \brief Every converged match is refined against a local map of this many keyframes, the current one
    * and those before it, placed by their current estimates (point-to-line, refineScan()) [keyframes];
    * default 5; range >= 0 (0: PSM's match stands, no refinement). */
  std::size_t refinement_keyframes = 5;
  /** \brief The local map the refinement aligns to. */
  LocalMapConfig local_map;
  /** \brief The refinement (max_correction_* bound how far it may move PSM's match). */
  RefinementConfig refinement;
  /** \brief When the beams are measured: the returns are deskewed with the sensor's velocity (from the
    * match against the previous scan) before the refinement and the local map; default instantaneous. */
  ScanTiming timing;
  /** \brief Trust the scans' timestamps: scale the constant-velocity prior to each scan's time step and
    * deskew with the velocity per second; default true. False, and from the first scan whose timestamp does
    * not follow the previous scan's (timestampFollows(): repeated, earlier or not finite) on: scan order,
    * the constant-velocity prior repeats the last scan-to-scan motion and the returns are not deskewed
    * (`timing` is in seconds, which such a log does not give). `polarscan odometry` and `slam` set it false
    * for a log whose timestamps repeat or go back anywhere (checkTimestamps(), docs/slam.md). */
  bool use_timestamps = true;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief A keyframe: its scan and its current pose estimate in the world (map) frame. */
struct Keyframe {
  std::size_t scan_index = 0;  ///< index of its scan in the sequence
  double timestamp = 0.0;      ///< [s]
  PolarScan scan;
  Pose2 pose = Pose2::Zero();  ///< [m, m, rad], world frame
  std::optional<Pose2> odometry;  ///< the log's odometry pose of its scan, where the log has one
  /** \brief Its returns in its frame, deskewed (OdometryConfig::timing) [m]; empty without refinement. */
  std::vector<Eigen::Vector2d> points;
};

/** \brief A relative pose measurement between two keyframes (an odometry edge or a loop closure). */
struct PoseConstraint {
  std::size_t from = 0;  ///< reference keyframe
  std::size_t to = 0;    ///< current keyframe
  Pose2 relative = Pose2::Zero();  ///< pose of `to` in the frame of `from` [m, m, rad]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< [m^2, rad^2]
  bool matched = false;  ///< false: the motion prior (the match failed)
  /** \brief The match and the log's odometry disagreed beyond OdometryConfig::odometry_gate: the pose graph
    * takes both, each under the robust loss, and the loop closures decide between them. */
  bool disputed = false;
  Pose2 odometry = Pose2::Zero();  ///< where disputed: the odometry's relative pose [m, m, rad]
  Eigen::Matrix3d odometry_covariance = Eigen::Matrix3d::Identity();  ///< its (scaled) covariance [m^2, rad^2]
};

/** \brief Where one scan of the sequence is: relative to the keyframe it was matched against. */
struct TrackedScan {
  double timestamp = 0.0;  ///< [s]
  std::size_t keyframe = 0;  ///< index into keyframes()
  Pose2 relative = Pose2::Zero();  ///< its pose in that keyframe's frame [m, m, rad]
  bool matched = false;  ///< the match converged (false: the motion prior stands)
  bool fused = false;    ///< the match was fused with the log's odometry
  bool refined = false;  ///< the match was refined against the local map
};

/** \brief Keyframe odometry: each scan is matched against the current keyframe (whose preprocessing PSM
  * keeps cached) from a motion prior, the log's odometry where it has one and else constant velocity (and
  * from both where they disagree, keeping the match with the smaller residual); a
  * scan farther than keyframe_distance or keyframe_angle from the keyframe, becomes
  * the next keyframe (a scan whose match failed keeps the prior and the keyframe), linked to the previous by a PoseConstraint carrying PSM's covariance.
  * Each converged match is first refined against a LocalMap of the last refinement_keyframes keyframes
  * (refineScan(), the returns deskewed by `timing`); the refined pose and covariance replace PSM's.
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
  /** \brief Scans whose PSM start the wide basin moved so far. */
  std::size_t wideBasinMoves() const { return wide_basin_moves_; }
  /** \brief Matches refined against the local map so far. */
  std::size_t refinedMatches() const { return refined_; }
  /** \brief Matches fused with the odometry so far. */
  std::size_t fusedMatches() const { return fused_; }
  /** \brief Converged matches outvoted by the odometry and constant velocity so far (match_outlier_gate). */
  std::size_t outvotedMatches() const { return outvoted_; }
  /** \brief The online scale of the wheel odometry's noise model (OdometryConfig::noise_scale). */
  const NoiseScale& odometryNoise() const { return odometry_noise_; }
  /** \brief The same for the constant-velocity prior. */
  const NoiseScale& constantVelocityNoise() const { return constant_velocity_noise_; }
  /** \brief Scans without odometry whose match failed from every prior and converged from the wide basin's
    * lost-track window around standing still so far (WideBasinConfig::lost_window_translation). */
  std::size_t widenedMatches() const { return widened_; }
  /** \brief Converged matches the odometry disputed and the map could not settle so far (the odometry stood;
    * WideBasinConfig::dispute_margin). */
  std::size_t disputedMatches() const { return disputed_; }
  /** \brief Scans whose match failed from every prior and that the map placed so far (without odometry only
    * where the refinement confirmed the pose; WideBasinConfig::map_fallback). */
  std::size_t placedOnMap() const { return placed_on_map_; }
  /** \brief False once tracking runs in scan order (OdometryConfig::use_timestamps false, or a timestamp that
    * did not follow the previous scan's). */
  bool timestampsUsed() const { return timed_; }
  const OdometryConfig& getConfig() const { return config_; }

 private:
  /** \brief The motion priors of a scan (world poses): from the odometry and from constant velocity,
    * whichever exist; the constant-velocity one only when it disagrees with the odometry. */
  std::vector<Pose2> motionPriors(const ScanFrame& frame) const;
  /** \brief The covariance of a motion by the wheel odometry model, or by the constant-velocity one, as
    * configured (with the edge floors). */
  Eigen::Matrix3d modelCovariance(const Pose2& motion, bool odometry) const;
  /** \brief modelCovariance() scaled by that prior's NoiseScale. */
  Eigen::Matrix3d priorCovariance(const Pose2& motion, bool odometry) const;
  /** \brief Records the errors of the odometry and constant-velocity priors against the converged match `m`
    * of a scan at `timestamp` in their NoiseScales. */
  void measurePriors(const ScanMatch& m, const std::optional<Pose2>& odometry_motion, double timestamp);
  /** \brief Fuses the match `m` (in place) with the odometry motion since the keyframe; true when fused. */
  bool fuse(ScanMatch& m, const Pose2& odometry_motion) const;
  /** \brief Squared Mahalanobis distance between the match and a predicted motion since the keyframe of
    * covariance `covariance`. */
  double distance(const ScanMatch& m, const Pose2& motion, const Eigen::Matrix3d& covariance) const;
  /** \brief The same for the translations alone (2 dof). */
  double translationDistance(const ScanMatch& m, const Pose2& motion, const Eigen::Matrix3d& covariance) const;
  /** \brief The match lies beyond match_outlier_gate from the odometry motion and from the constant-velocity
    * prior of a scan at `timestamp`. */
  bool outvotedByPriors(const ScanMatch& m, const Pose2& odometry_motion, double timestamp) const;
  /** \brief The world pose of a scan at `timestamp` by constant velocity; none before the second scan. */
  std::optional<Pose2> constantVelocityPrior(double timestamp) const;
  Eigen::Matrix3d edgeCovariance(const Eigen::Matrix3d& match) const;
  /** \brief Refines the converged match `m` (in place) of scan `points` against the local map, from the
    * motion `prior` where the map leaves a direction degenerate; true when the refinement converged. */
  bool refine(ScanMatch& m, const std::vector<Eigen::Vector2d>& points, const Pose2& prior);
  /** \brief Where PSM failed from every prior: makes `m` (at the wide basin's pose of map `score`, `refined` when
    * the refinement against the local map converged) the scan's match, unless the basin's pose alone scores
    * under fallback_min_score or the odometry and constant velocity outvote it (then `outvoted`). */
  void placeOnMap(ScanMatch& m, bool refined, double score, const std::optional<Pose2>& odometry_motion,
                  double timestamp, bool& outvoted);
  /** \brief Rebuilds the local map and the wide basin's grid around the current keyframe from the keyframes'
    * current poses. */
  void rebuildLocalMap();
  /** \brief The wide basin's match from the motion prior `start` (current keyframe frame). */
  CorrelativeMatch wideBasin(const std::vector<Eigen::Vector2d>& points, const Pose2& start,
                                 const Eigen::Matrix3d& covariance);

  OdometryConfig config_;
  ScanMatcher matcher_;
  Pose2 origin_ = Pose2::Zero();
  std::vector<Keyframe> keyframes_;
  std::vector<PoseConstraint> constraints_;
  std::vector<TrackedScan> scans_;
  std::optional<Pose2> last_odometry_;
  std::size_t failed_ = 0;
  std::size_t fused_ = 0;
  std::size_t outvoted_ = 0;
  std::size_t disputed_ = 0;
  std::size_t placed_on_map_ = 0;
  std::size_t widened_ = 0;
  std::size_t refined_ = 0;
  LocalMap local_map_;
  CorrelativeScanMatcher wide_basin_;
  bool local_map_stale_ = true;
  std::size_t wide_basin_moves_ = 0;
  bool timed_ = true;
  NoiseScale odometry_noise_;
  NoiseScale constant_velocity_noise_;
};

}  // namespace slam
}  // namespace polarscan
