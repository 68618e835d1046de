#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <pcl/registration/registration.h>

#include <polarscan/correlative/correlative_scan_matcher.h>

namespace polarscan {

/** \brief The wide basin as a pcl::Registration: a correlative search (CorrelativeScanMatcher, Olson 2009 by
  * the branch and bound of Hess et al. 2016) of the source scan against the target's probability grid in a
  * window around the guess, then a local matcher from its pose for the final pose and covariance
  * (PolarScanMatching by default; any pcl::Registration, or none). So it goes where ICP or PSM go, with a
  * basin of the window's size instead of theirs (decimetres).
  *
  * Source = current scan, target = reference scan (common/scan_cloud.h: one point per beam in bearing
  * order, NaN for no return, or invalid beams dropped); getFinalTransformation() is the pose of the current
  * sensor in the reference frame, a rotation about z plus (x, y, 0), and the guess is read the same way.
  *
  * Failures never throw out of align(): hasConverged() is false and getFailureMessage() says why. When the
  * correlative search converges and the refinement fails, the correlative pose stands (converged,
  * getRefinementMessage() says why); when the search finds nothing in the window (it missed the truth, too
  * few returns score min_score), the refinement runs from the guess, and the match fails only when both
  * fail.
  *
  * Thread safety: one matcher per thread, as PCL's registrations.
  */
template <typename PointSource, typename PointTarget>
class CorrelativeScanMatching : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;
  using PointCloudSource = typename Base::PointCloudSource;
  using PointCloudTargetConstPtr = typename Base::PointCloudTargetConstPtr;
  using Matrix4 = typename Base::Matrix4;
  using RefinementPtr = typename Base::Ptr;
  using Ptr = pcl::shared_ptr<CorrelativeScanMatching<PointSource, PointTarget>>;
  using ConstPtr = pcl::shared_ptr<const CorrelativeScanMatching<PointSource, PointTarget>>;

  /** \brief With a PolarScanMatching of default parameters as the refinement. */
  CorrelativeScanMatching();
  ~CorrelativeScanMatching() override = default;

  /** \brief Sets the reference scan; its grid is rebuilt on the next align(). */
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override;

  /** \brief The correlative matcher's parameters (grid, depth, min_score, ...); the grid is rebuilt. */
  void setConfig(const CorrelativeMatcherConfig& config);
  const CorrelativeMatcherConfig& getConfig() const { return config_; }
  /** \brief Half-widths of the poses searched around the guess [m, m, rad]; default 0.5 m, 0.5 m, 20 deg;
    * each >= 0. */
  void setSearchWindow(const SearchWindow& window) { window_ = window; }
  const SearchWindow& getSearchWindow() const { return window_; }
  /** \brief The matcher run from the correlative pose (PolarScanMatching by default); nullptr: none, the
    * correlative pose is the result. */
  void setRefinement(const RefinementPtr& refinement) { refinement_ = refinement; }
  const RefinementPtr& getRefinement() const { return refinement_; }

  /** \name Outcome of the last align() */
  ///@{
  /** \brief Why the match failed; empty when it converged. */
  const std::string& getFailureMessage() const { return failure_; }
  /** \brief Why the refinement failed (the correlative pose then stands); empty when it converged or none. */
  const std::string& getRefinementMessage() const { return refinement_failure_; }
  /** \brief The correlative search's own outcome (pose before the refinement, score, cost). */
  const CorrelativeMatch& getCorrelativeMatch() const { return correlative_; }
  /** \brief Covariance of (x, y, theta) [m^2, rad^2]: the refinement's where it reports one (PSM), else the
    * quantisation of the search (a uniform cell and angular step). */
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
  void fail(PointCloudSource& output, const Eigen::Vector3d& pose, const std::string& why);

  CorrelativeMatcherConfig config_;
  SearchWindow window_;
  CorrelativeScanMatcher matcher_;
  bool target_changed_ = true;
  RefinementPtr refinement_;
  CorrelativeMatch correlative_;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  std::string failure_ = "align() has not run";
  std::string refinement_failure_;
};

}  // namespace polarscan
