#pragma once

#include <string>

#include <Eigen/Core>
#include <pcl/registration/registration.h>

#include <polarscan/pointline/scan_lines.h>
#include <polarscan/pointline/scan_refinement.h>

namespace polarscan {

/** \brief A match polished by point-to-line alignment, as a pcl::Registration: a matcher (PolarScanMatching
  * by default; a CorrelativeScanMatching, ICP, or none) runs from the guess, then refineScan() aligns the
  * source's returns to the lines of the target (ScanLines: PL-ICP's metric, Censi 2008) twice, from the
  * matcher's pose and from the guess. Of the two that converge, the one with more returns on a line wins,
  * the guess's on a tie: where the scans cannot tell two poses apart (a corridor along its axis) the prior
  * stands, and a guess better than the match is not thrown away (the Radish infinite-corridor keyframes:
  * the odometry guess is within 5 cm / 1 deg on 70.7 % of pairs, PSM alone on 53.4 %).
  *
  * Source = current scan, target = reference scan, in the layout of common/scan_cloud.h (one point per beam
  * in bearing order, NaN for no return, or invalid beams dropped); getFinalTransformation() is the pose of
  * the current sensor in the reference frame, a rotation about z plus (x, y, 0).
  *
  * Failures never throw out of align(): when neither refinement converges the matcher's pose stands
  * (converged when the matcher converged; getRefinementMessage() says why), and the match fails only when
  * both fail (hasConverged() false, getFailureMessage()).
  *
  * Thread safety: one object per thread, as PCL's registrations.
  */
template <typename PointSource, typename PointTarget>
class PointToLineRefinement : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;
  using PointCloudSource = typename Base::PointCloudSource;
  using PointCloudTargetConstPtr = typename Base::PointCloudTargetConstPtr;
  using Matrix4 = typename Base::Matrix4;
  using MatcherPtr = typename Base::Ptr;
  using Ptr = pcl::shared_ptr<PointToLineRefinement<PointSource, PointTarget>>;
  using ConstPtr = pcl::shared_ptr<const PointToLineRefinement<PointSource, PointTarget>>;

  /** \brief With a PolarScanMatching of default parameters as the matcher and defaultConfig(). */
  PointToLineRefinement();
  ~PointToLineRefinement() override = default;

  /** \brief Sets the reference scan; its lines are rebuilt on the next align(). */
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override;

  /** \brief The matcher run first (PolarScanMatching by default); nullptr: the guess is the only start. */
  void setMatcher(const MatcherPtr& matcher) { matcher_ = matcher; }
  const MatcherPtr& getMatcher() const { return matcher_; }
  /** \brief The refinement's parameters; default defaultConfig(). */
  void setConfig(const RefinementConfig& config);
  const RefinementConfig& getConfig() const { return config_; }
  /** \brief How the target's lines are taken; the lines are rebuilt. */
  void setLinesConfig(const ScanLinesConfig& config);
  const ScanLinesConfig& getLinesConfig() const { return lines_config_; }

  /** \brief RefinementConfig's defaults with loss_scale 0.05 m: a line through two returns of one scan
    * carries their range noise and the chord of the surface between them, several times the noise of a
    * line fitted to many scans (0.01 m). On the Radish keyframe pairs 0.05 to 0.1 m score alike
    * (docs/evaluation.md). */
  static RefinementConfig defaultConfig();

  /** \name Outcome of the last align() */
  ///@{
  /** \brief Why the match failed; empty when it converged. */
  const std::string& getFailureMessage() const { return failure_; }
  /** \brief Why neither refinement converged (the matcher's pose then stands); empty when one did. */
  const std::string& getRefinementMessage() const { return refinement_failure_; }
  /** \brief The refinement whose pose was taken (converged == false when none was). */
  const Refinement& getRefinement() const { return refinement_; }
  /** \brief Whether that refinement started from the guess rather than the matcher's pose. */
  bool startedFromGuess() const { return from_guess_; }
  /** \brief Covariance of (x, y, theta) [m^2, rad^2]: the refinement's, else the matcher's where it reports
    * one (PSM), else identity. */
  const Eigen::Matrix3d& getCovariance() const { return covariance_; }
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

 private:
  void finish(PointCloudSource& output, const Eigen::Vector3d& pose);

  MatcherPtr matcher_;
  RefinementConfig config_ = defaultConfig();
  ScanLinesConfig lines_config_;
  std::optional<ScanLines> lines_;
  Refinement refinement_;
  bool from_guess_ = false;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  std::string failure_ = "align() has not run";
  std::string refinement_failure_;
};

}  // namespace polarscan
