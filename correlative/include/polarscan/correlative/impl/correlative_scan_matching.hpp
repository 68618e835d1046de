#pragma once

#include <cmath>
#include <limits>

#include <pcl/common/transforms.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/correlative/correlative_scan_matching.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/registration/registration_outcome.h>

namespace polarscan {

template <typename PointSource, typename PointTarget>
CorrelativeScanMatching<PointSource, PointTarget>::CorrelativeScanMatching()
    : refinement_(std::make_shared<PolarScanMatching<PointSource, PointTarget>>()) {
  reg_name_ = "CorrelativeScanMatching";
  window_.x = window_.y = 0.5;
  window_.theta = 20.0 * M_PI / 180.0;
}

template <typename PointSource, typename PointTarget>
void CorrelativeScanMatching<PointSource, PointTarget>::setInputTarget(const PointCloudTargetConstPtr& cloud) {
  Base::setInputTarget(cloud);
  target_changed_ = true;
}

template <typename PointSource, typename PointTarget>
void CorrelativeScanMatching<PointSource, PointTarget>::setConfig(const CorrelativeMatcherConfig& config) {
  config_ = config;
  target_changed_ = true;
}

template <typename PointSource, typename PointTarget>
void CorrelativeScanMatching<PointSource, PointTarget>::fail(PointCloudSource& output, const Eigen::Vector3d& pose,
                                                             const std::string& why) {
  failure_ = why;
  converged_ = false;
  final_transformation_ = transformation_ = planarTransform(pose);
  pcl::transformPointCloud(output, output, final_transformation_);
}

template <typename PointSource, typename PointTarget>
void CorrelativeScanMatching<PointSource, PointTarget>::computeTransformation(PointCloudSource& output,
                                                                              const Matrix4& guess) {
  refinement_failure_.clear();
  correlative_ = CorrelativeMatch();
  const Eigen::Vector3d start = planarPose(guess);
  try {
    if (target_changed_) {
      matcher_ = CorrelativeScanMatcher(config_);
      matcher_.setReference({{planarPoints(*target_, config_.max_range), Eigen::Vector3d::Zero()}});
      target_changed_ = false;
    }
  } catch (const std::exception& e) {  // a parameter out of range, a target spanning too many cells
    fail(output, start.allFinite() ? start : Eigen::Vector3d::Zero(), e.what());
    return;
  }
  correlative_ = matcher_.match(planarPoints(*input_, config_.max_range), start, window_);
  nr_iterations_ = 1;
  if (!correlative_.converged && !refinement_) {
    fail(output, correlative_.pose, correlative_.message);
    return;
  }
  // The quantisation of the search: a uniform error over a cell and an angular step.
  const double r = config_.grid.resolution;
  const double step = config_.angular_step > 0.0 ? config_.angular_step : r / std::max(config_.max_range, r);
  covariance_ = Eigen::Vector3d(r * r / 12.0, r * r / 12.0, step * step / 12.0).asDiagonal();
  // The refinement from the correlative pose, or from the guess where the search found nothing (the window
  // missed the truth, or too few returns score): the wide basin helps, it never takes the local match away.
  Eigen::Vector3d pose = correlative_.pose;
  failure_.clear();
  converged_ = true;
  if (refinement_) {
    refinement_->setInputSource(input_);
    refinement_->setInputTarget(target_);
    PointCloudSource refined;
    refinement_->align(refined, planarTransform(correlative_.converged ? pose : start));
    const RegistrationOutcome refined_outcome = outcomeOf(*refinement_);
    if (refined_outcome.converged) {
      pose = refined_outcome.pose;
      if (refined_outcome.covariance) covariance_ = *refined_outcome.covariance;
    } else {
      refinement_failure_ = refined_outcome.failure;
      if (!correlative_.converged) {
        fail(output, correlative_.pose, correlative_.message + "; " + refinement_failure_);
        return;
      }
    }
  }
  final_transformation_ = transformation_ = planarTransform(pose);
  pcl::transformPointCloud(output, output, final_transformation_);
}

}  // namespace polarscan
