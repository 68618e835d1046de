#pragma once

#include <string>

#include <Eigen/Core>
#include <pcl/registration/registration.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/filters/scan_restorer.h>
#include <polarscan/registration/scan_cloud_reader.h>
#include <polarscan/robust/moved_returns.h>

namespace polarscan {

/** \brief What the robust pipeline does with the returns it found moved before matching again. */
enum class MovedTargetHandling {
  kRemove,   ///< no return on those beams (the default: what the measurements in docs/restoration.md favour)
  kRestore,  ///< the paper's interpolation of the static surface behind them (Section 3.4); where a run
             ///< cannot be restored (no anchor, the occlusion test fails) its beams are removed
};

/** \brief "remove" or "restore". */
const char* toString(MovedTargetHandling handling);

/** \brief Parameters of the robust pipeline, one struct per stage. */
struct RobustMatchingConfig {
  /** \brief The cross-scan detection (robust/moved_returns.h). */
  MovedReturnParameters detection;
  /** \brief Remove or restore the moved returns; default kRemove. */
  MovedTargetHandling handling = MovedTargetHandling::kRemove;
  /** \brief The restoration used by kRestore (its interpolation, Section 3.4; targets come from detection). */
  RestorationParameters restoration;
  /** \brief Detect-and-rematch rounds after the first match; the loop also ends as soon as the targets
    * stop changing [rounds]; default 2; range 1 to 10. */
  int max_rounds = 2;
  /** \brief Standard deviation of the first match's translation when the matcher reports no covariance
    * (ICP, NDT) or did not converge [m]; default 0.05; range >= 0. */
  double fallback_translation_sigma = 0.05;
  /** \brief The same for the rotation [rad]; default 0.5 deg; range >= 0. */
  double fallback_rotation_sigma = 0.5 * M_PI / 180.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate(double angle_increment) const;
};

/** \brief Scan matching that restores what moved (Lee et al. 2013 with cross-scan motion detection): match,
  * detect the returns each scan saw of objects that moved (MovedReturnDetector), remove or restore them in
  * both scans, match again from the first estimate; repeat while the targets change (max_rounds).
  *
  * A pcl::Registration, so it goes where pcl::IterativeClosestPoint goes; the matcher inside is
  * PolarScanMatching by default and can be any pcl::Registration (setMatcher), e.g. ICP for the
  * side-by-side comparison. Clouds follow the scan model of common/scan_cloud.h (source = current scan,
  * target = reference scan); getFinalTransformation() is the pose of the current sensor in the reference
  * frame. PolarScanMatching gets the beam layout with NaN and the scans' grids, other matchers the NaN-free
  * clouds (PCL's asserts abort on NaN).
  *
  * Failures never throw out of align(): hasConverged() is false and getFailureMessage() says why (a cloud
  * off the scan model, the matcher's own failure). When a rematch fails after a converged first match,
  * the converged estimate stands and hasConverged() stays true.
  *
  * Thread safety: one RobustScanMatching per thread, each with its own inner matcher (setMatcher); input
  * clouds, the target included, may be shared between threads (test/robust/test_concurrent_matching.cpp).
  */
template <typename PointSource, typename PointTarget>
class RobustScanMatching : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;
  using PointCloudSource = typename Base::PointCloudSource;
  using PointCloudTarget = typename Base::PointCloudTarget;
  using Matrix4 = typename Base::Matrix4;
  using Matcher = Base;
  using MatcherPtr = typename Base::Ptr;
  using Ptr = pcl::shared_ptr<RobustScanMatching<PointSource, PointTarget>>;
  using ConstPtr = pcl::shared_ptr<const RobustScanMatching<PointSource, PointTarget>>;

  /** \brief With a PolarScanMatching of default parameters inside. */
  RobustScanMatching();
  ~RobustScanMatching() override = default;

  /** \brief The scans; an empty or null cloud unsets the scan (PCL would keep the previous one): align()
    * then does nothing (PCL_ERROR) and hasConverged() is false with the reason in getFailureMessage(). */
  void setInputTarget(const typename Base::PointCloudTargetConstPtr& cloud) override;
  void setInputSource(const typename Base::PointCloudSourceConstPtr& cloud) override;

  /** \brief The matcher run on the raw and on the cleaned scans; default PolarScanMatching. */
  void setMatcher(const MatcherPtr& matcher);
  const MatcherPtr& getMatcher() const { return matcher_; }

  /** \brief All parameters at once. */
  void setConfig(const RobustMatchingConfig& config) { config_ = config; }
  const RobustMatchingConfig& getConfig() const { return config_; }
  /** \brief Detection parameters (robust/moved_returns.h). */
  void setDetectionParameters(const MovedReturnParameters& p) { config_.detection = p; }
  /** \brief Remove (default) or restore the moved returns. */
  void setTargetHandling(MovedTargetHandling handling) { config_.handling = handling; }
  MovedTargetHandling getTargetHandling() const { return config_.handling; }
  /** \brief The interpolation used by kRestore; default kLinear. */
  void setInterpolation(Interpolation interpolation) { config_.restoration.interpolation = interpolation; }
  Interpolation getInterpolation() const { return config_.restoration.interpolation; }
  /** \brief Rounds of detection and rematching [rounds]; default 2; range 1 to 10. */
  void setMaxRounds(int rounds) { config_.max_rounds = rounds; }
  int getMaxRounds() const { return config_.max_rounds; }

  /** \brief The grids of the scans (beam_count 0 = infer from each cloud, the default). */
  void setSourceScanGeometry(const ScanGeometry& geometry) { source_geometry_ = geometry; }
  void setTargetScanGeometry(const ScanGeometry& geometry) { target_geometry_ = geometry; }

  /** \name Outcome of the last align() */
  ///@{
  /** \brief Why the match failed; empty when it converged. */
  const std::string& getFailureMessage() const { return failure_; }
  /** \brief The moved returns of the source (current) and target (reference) scan in the last round. */
  const MovedReturns& getSourceMovedReturns() const { return source_moved_; }
  const MovedReturns& getTargetMovedReturns() const { return target_moved_; }
  /** \brief Rematches run (0: nothing moved, the first match stands). */
  int getRematchCount() const { return rematches_; }
  /** \brief Wall time of the last align() spent detecting the moved returns and removing or restoring them,
    * both scans, all rounds [us]; the rest of align() is the matcher's. */
  double getCleaningMicroseconds() const { return cleaning_us_; }
  /** \brief Covariance of (x, y, theta) of the final match (the matcher's, or the fallback sigmas). */
  const Eigen::Matrix3d& getCovariance() const { return covariance_; }
  /** \brief The restoration of each scan in the last round (kRestore only): segments, targets, runs. */
  const RestorationDiagnostics& getSourceRestoration() const { return source_restorer_.getDiagnostics(); }
  const RestorationDiagnostics& getTargetRestoration() const { return target_restorer_.getDiagnostics(); }
  /** \brief The scans as the last rematch saw them (moved returns removed or restored), beam layout; empty
    * when the last align() ran no rematch. */
  const PointCloudSource& getCleanedSource() const { return *clean_source_; }
  const PointCloudTarget& getCleanedTarget() const { return *clean_target_; }
  ///@}

 protected:
  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

  using Base::converged_;
  using Base::final_transformation_;
  using Base::input_;
  using Base::nr_iterations_;
  using Base::reg_name_;
  using Base::target_;
  using Base::transformation_;
  using Base::tree_;

 private:
  /** \brief Aligns the matcher on (source, target) from `guess`; updates pose_, covariance_, converged
    * state; returns whether it converged. */
  bool runMatcher(const typename PointCloudSource::ConstPtr& source, const typename PointCloudTarget::ConstPtr& target,
                  const Eigen::Vector3d& guess, std::string& reason);
  /** \brief `scan` with `moved`'s targets removed or restored, as a cloud of one point per beam; `detector` found
    * them and holds the scan's segmentation, which the restorer reuses where both segment alike. */
  template <typename PointT>
  void clean(const PolarScan& scan, const MovedReturns& moved, const MovedReturnDetector& detector,
             ScanRestorer& restorer, pcl::PointCloud<PointT>& out);
  /** \brief The cloud the matcher sees: as is for PolarScanMatching, else without NaN points. */
  template <typename PointT>
  typename pcl::PointCloud<PointT>::ConstPtr matcherInput(const typename pcl::PointCloud<PointT>::ConstPtr& cloud) const;
  Eigen::Matrix3d fallbackCovariance() const;

  MatcherPtr matcher_;
  bool matcher_is_psm_ = true;
  RobustMatchingConfig config_;
  ScanGeometry source_geometry_;
  ScanGeometry target_geometry_;
  ScanCloudReader<PointSource> source_reader_;
  ScanCloudReader<PointTarget> target_reader_;
  PolarScan source_scan_;
  PolarScan target_scan_;
  BeamTable beams_;
  MovedReturnDetector target_detector_, source_detector_;  // one per scan: each keeps its scan's segmentation
  ScanRestorer source_restorer_;
  ScanRestorer target_restorer_;
  MovedReturns source_moved_;
  MovedReturns target_moved_;
  typename PointCloudSource::Ptr clean_source_;
  typename PointCloudTarget::Ptr clean_target_;
  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  std::string failure_;
  int rematches_ = 0;
  double cleaning_us_ = 0.0;

 public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace polarscan

#ifdef PCL_NO_PRECOMPILE
#include <polarscan/robust/impl/robust_scan_matching.hpp>
#endif
