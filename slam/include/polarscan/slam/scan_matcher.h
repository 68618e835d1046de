#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/registration/polar_scan_matcher.h>
#include <polarscan/registration/psm_config.h>
#include <polarscan/robust/robust_scan_matching.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief Which matcher the SLAM front end and the loop verifier run. */
struct ScanMatcherConfig {
  /** \brief PSM parameters ("preset" zeros are filled from `sensor` or the scans' grid). */
  PsmConfig psm;
  /** \brief Sensor preset of PSM; empty = from the grid (the default). */
  std::optional<SensorModel> sensor;
  /** \brief Run the robust pipeline (match, remove or restore what moved, rematch: robust/) instead of PSM
    * alone; default false (PSM alone: the reference's preprocessing is cached between matches). */
  bool robust = false;
  /** \brief The robust pipeline's parameters (used when `robust`). */
  RobustMatchingConfig robust_config;
};

/** \brief The outcome of one scan match: the pose of the current sensor in the reference frame. */
struct ScanMatch {
  Pose2 pose = Pose2::Zero();
  /** \brief Covariance of `pose` [m^2, rad^2] (PSM's, from the final residuals). */
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  bool converged = false;
  /** \brief Why it failed; empty when converged. */
  std::string message;
  /** \brief Mean |r_ref - r_cur| over the bearings used [m] (NaN when none). */
  double mean_residual = 0.0;
  /** \brief Bearings used by the final residual. */
  std::size_t used_bearings = 0;
};

/** \brief Matches scans against one reference scan that stays cached (a keyframe, or a loop candidate):
  * PolarScanMatcher on the polar scans directly, or the robust pipeline (RobustScanMatching around PSM).
  */
class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherConfig& config = ScanMatcherConfig());
  ~ScanMatcher();
  ScanMatcher(ScanMatcher&&) noexcept;
  ScanMatcher& operator=(ScanMatcher&&) noexcept;

  /** \brief Makes `reference` the scan matched against; its preprocessing is cached until the next call.
    * \throws std::invalid_argument when the PSM parameters resolved for its grid are out of range. */
  void setReference(const PolarScan& reference);
  /** \brief Matches `current` against the reference from `guess` (current in reference frame). Never throws:
    * a failure comes back with converged false, a message and pose = the guess. */
  ScanMatch match(const PolarScan& current, const Pose2& guess);

  const ScanMatcherConfig& getConfig() const { return config_; }

 private:
  using Point = pcl::PointXYZ;
  ScanMatcherConfig config_;
  ScanGeometry resolved_for_;
  PolarScanMatcher psm_;
  std::unique_ptr<RobustScanMatching<Point, Point>> robust_;
  pcl::PointCloud<Point>::Ptr reference_cloud_;
  ScanGeometry reference_geometry_;
};

}  // namespace slam
}  // namespace polarscan
