#pragma once

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include <pcl/common/transforms.h>
#include <pcl/filters/filter.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/registration/finite_point_search.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/registration/registration_outcome.h>
#include <polarscan/robust/robust_scan_matching.h>

namespace polarscan {

namespace detail {
/** Reads pcl::Registration's protected iteration counter of any Registration through a member pointer. */
template <typename Registration>
struct IterationCount : Registration {
  static int of(const Registration& r) { return r.*(&IterationCount::nr_iterations_); }
};
}  // namespace detail

template <typename PointSource, typename PointTarget>
RobustScanMatching<PointSource, PointTarget>::RobustScanMatching()
    : clean_source_(new PointCloudSource), clean_target_(new PointCloudTarget) {
  reg_name_ = "RobustScanMatching";
  tree_.reset(new FiniteTargetSearch<PointTarget>());  // align() never needs the base class's kd-tree
  setMatcher(MatcherPtr(new PolarScanMatching<PointSource, PointTarget>));
  failure_ = "align() has not run";
}

template <typename PointSource, typename PointTarget>
void RobustScanMatching<PointSource, PointTarget>::setInputTarget(const typename Base::PointCloudTargetConstPtr& cloud) {
  if (!cloud || cloud->empty()) {  // PCL would keep the previous target; align() then does nothing
    target_.reset();
    converged_ = false;
    failure_ = "the target cloud is empty or missing (align() does nothing until a scan is set)";
    return;
  }
  Base::setInputTarget(cloud);
}

template <typename PointSource, typename PointTarget>
void RobustScanMatching<PointSource, PointTarget>::setInputSource(const typename Base::PointCloudSourceConstPtr& cloud) {
  if (!cloud || cloud->empty()) {
    input_.reset();
    converged_ = false;
    failure_ = "the source cloud is empty or missing (align() does nothing until a scan is set)";
    return;
  }
  Base::setInputSource(cloud);
}

template <typename PointSource, typename PointTarget>
void RobustScanMatching<PointSource, PointTarget>::setMatcher(const MatcherPtr& matcher) {
  matcher_ = matcher;
  matcher_is_psm_ = dynamic_cast<PolarScanMatching<PointSource, PointTarget>*>(matcher.get()) != nullptr;
}

template <typename PointSource, typename PointTarget>
Eigen::Matrix3d RobustScanMatching<PointSource, PointTarget>::fallbackCovariance() const {
  const double t = config_.fallback_translation_sigma, r = config_.fallback_rotation_sigma;
  return Eigen::Vector3d(t * t, t * t, r * r).asDiagonal();
}

template <typename PointSource, typename PointTarget>
template <typename PointT>
typename pcl::PointCloud<PointT>::ConstPtr RobustScanMatching<PointSource, PointTarget>::matcherInput(
    const typename pcl::PointCloud<PointT>::ConstPtr& cloud) const {
  if (matcher_is_psm_) return cloud;
  typename pcl::PointCloud<PointT>::Ptr finite(new pcl::PointCloud<PointT>);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(*cloud, *finite, kept);
  return finite;
}

template <typename PointSource, typename PointTarget>
bool RobustScanMatching<PointSource, PointTarget>::runMatcher(const typename PointCloudSource::ConstPtr& source,
                                                             const typename PointCloudTarget::ConstPtr& target,
                                                             const Eigen::Vector3d& guess, std::string& reason) {
  if (auto* psm = dynamic_cast<PolarScanMatching<PointSource, PointTarget>*>(matcher_.get())) {
    psm->setSourceScanGeometry(source_scan_.geometry);
    psm->setTargetScanGeometry(target_scan_.geometry);
  }
  matcher_->setInputTarget(matcherInput<PointTarget>(target));
  matcher_->setInputSource(matcherInput<PointSource>(source));
  PointCloudSource aligned;
  matcher_->align(aligned, planarTransform(guess));
  nr_iterations_ += detail::IterationCount<Base>::of(*matcher_);
  const RegistrationOutcome outcome = outcomeOf(*matcher_);
  if (!outcome.converged) {
    reason = outcome.failure;
    return false;
  }
  pose_ = outcome.pose;
  covariance_ = outcome.covariance ? *outcome.covariance : fallbackCovariance();
  return true;
}

template <typename PointSource, typename PointTarget>
template <typename PointT>
void RobustScanMatching<PointSource, PointTarget>::clean(const PolarScan& scan, const MovedReturns& moved,
                                                         const MovedReturnDetector& detector, ScanRestorer& restorer,
                                                         pcl::PointCloud<PointT>& out) {
  const std::size_t n = scan.ranges.size();
  out.clear();
  out.resize(n);
  out.width = static_cast<std::uint32_t>(n);
  out.height = 1;
  out.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto set = [&](std::size_t i, double x, double y) {
    out[i].x = static_cast<float>(x);
    out[i].y = static_cast<float>(y);
    out[i].z = std::isfinite(x) ? 0.0f : nan;
  };
  if (config_.handling == MovedTargetHandling::kRestore) {
    const bool shared = !moved.targets.empty() && config_.detection.segmentation == config_.restoration.segmentation;
    const ScanPoints& restored = shared ? restorer.restore(scan, moved.targets, detector.getSegmentation())
                                        : restorer.restore(scan, moved.targets);
    for (std::size_t i = 0; i < n; ++i) set(i, restored[i].x(), restored[i].y());
    const RestorationDiagnostics& d = restorer.getDiagnostics();
    for (const RestorationTarget& t : moved.targets)  // runs the interpolation could not restore: removed
      for (std::size_t i = t.first; i <= t.last; ++i)
        if (!d.restored[i]) set(i, nan, nan);
    return;
  }
  beams_.build(scan.geometry);
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (next < moved.targets.size() && moved.targets[next].last < i) ++next;
    const bool removed = next < moved.targets.size() && moved.targets[next].first <= i;
    const float r = removed ? nan : scan.ranges[i];
    set(i, r * beams_.cos[i], r * beams_.sin[i]);
  }
}

template <typename PointSource, typename PointTarget>
void RobustScanMatching<PointSource, PointTarget>::computeTransformation(PointCloudSource& output,
                                                                         const Matrix4& guess) {
  converged_ = false;
  nr_iterations_ = 0;
  failure_.clear();
  rematches_ = 0;
  cleaning_us_ = 0.0;
  source_moved_ = MovedReturns();
  target_moved_ = MovedReturns();
  clean_source_->clear();
  clean_target_->clear();
  const Eigen::Vector3d start = planarPose(guess);
  pose_ = start.allFinite() ? start : Eigen::Vector3d::Zero();
  covariance_ = fallbackCovariance();
  const auto publish = [&]() {
    final_transformation_ = planarTransform(pose_);
    transformation_ = final_transformation_;
    pcl::transformPointCloud(*input_, output, final_transformation_);
  };
  try {
    if (!start.allFinite()) throw std::invalid_argument("the initial guess is not finite");
    target_reader_.read(*target_, target_geometry_, target_scan_, "target cloud");
    source_reader_.read(*input_, source_geometry_, source_scan_, "source cloud");
    config_.validate(target_scan_.geometry.angle_increment);
    source_restorer_.setParameters(config_.restoration);
    target_restorer_.setParameters(config_.restoration);
    target_detector_.setParameters(config_.detection);
    source_detector_.setParameters(config_.detection);
    std::string reason;
    converged_ = runMatcher(input_, target_, pose_, reason);
    if (!converged_) failure_ = "first match: " + reason;
    Eigen::Vector3d detected_at = pose_;
    for (int round = 0; round < config_.max_rounds; ++round) {
      // A rematch that moved no return within 10 m by a tenth of the margin leaves the targets as they are.
      if (round > 0 && (pose_ - detected_at).head<2>().norm() + 10.0 * std::abs(pose_.z() - detected_at.z()) <
                           0.1 * config_.detection.min_margin)
        break;
      detected_at = pose_;
      const auto cleaning_start = std::chrono::steady_clock::now();
      const auto cleaningDone = [&]() {
        cleaning_us_ += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - cleaning_start).count();
      };
      const MovedReturns& target_moved = target_detector_.detect(target_scan_, source_scan_, pose_, covariance_);
      const MovedReturns& source_moved =
          source_detector_.detect(source_scan_, target_scan_, inversePlanarPose(pose_), covariance_);
      const auto same = [](const MovedReturns& a, const MovedReturns& b) {
        if (a.targets.size() != b.targets.size()) return false;
        for (std::size_t k = 0; k < a.targets.size(); ++k)
          if (a.targets[k].first != b.targets[k].first || a.targets[k].last != b.targets[k].last) return false;
        return true;
      };
      if (same(target_moved, target_moved_) && same(source_moved, source_moved_)) {  // incl. nothing moved
        cleaningDone();
        break;
      }
      target_moved_ = target_moved;
      source_moved_ = source_moved;
      clean(target_scan_, target_moved_, target_detector_, target_restorer_, *clean_target_);
      clean(source_scan_, source_moved_, source_detector_, source_restorer_, *clean_source_);
      cleaningDone();
      ++rematches_;
      if (runMatcher(clean_source_, clean_target_, pose_, reason)) {
        converged_ = true;
        failure_.clear();
      } else {
        if (!converged_) failure_ = "rematch " + std::to_string(rematches_) + ": " + reason;
        break;
      }
    }
  } catch (const std::exception& e) {
    converged_ = false;
    failure_ = e.what();
  }
  if (!converged_ && failure_.empty()) failure_ = "did not converge";
  publish();
}

}  // namespace polarscan
