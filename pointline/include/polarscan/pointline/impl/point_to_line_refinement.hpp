#pragma once

#include <exception>
#include <vector>

#include <pcl/common/transforms.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/pointline/point_to_line_refinement.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/registration/registration_outcome.h>

namespace polarscan {

template <typename PointSource, typename PointTarget>
PointToLineRefinement<PointSource, PointTarget>::PointToLineRefinement()
    : matcher_(std::make_shared<PolarScanMatching<PointSource, PointTarget>>()) {
  reg_name_ = "PointToLineRefinement";
}

template <typename PointSource, typename PointTarget>
RefinementConfig PointToLineRefinement<PointSource, PointTarget>::defaultConfig() {
  RefinementConfig c;
  c.loss_scale = 0.05;
  return c;
}

template <typename PointSource, typename PointTarget>
void PointToLineRefinement<PointSource, PointTarget>::setInputTarget(const PointCloudTargetConstPtr& cloud) {
  Base::setInputTarget(cloud);
  lines_.reset();
}

template <typename PointSource, typename PointTarget>
void PointToLineRefinement<PointSource, PointTarget>::setConfig(const RefinementConfig& config) {
  config.validate();
  config_ = config;
}

template <typename PointSource, typename PointTarget>
void PointToLineRefinement<PointSource, PointTarget>::setLinesConfig(const ScanLinesConfig& config) {
  config.validate();
  lines_config_ = config;
  lines_.reset();
}

template <typename PointSource, typename PointTarget>
void PointToLineRefinement<PointSource, PointTarget>::finish(PointCloudSource& output, const Eigen::Vector3d& pose) {
  final_transformation_ = transformation_ = planarTransform(pose);
  pcl::transformPointCloud(output, output, final_transformation_);
}

template <typename PointSource, typename PointTarget>
void PointToLineRefinement<PointSource, PointTarget>::computeTransformation(PointCloudSource& output,
                                                                            const Matrix4& guess) {
  failure_.clear();
  refinement_failure_.clear();
  refinement_ = Refinement();
  from_guess_ = false;
  covariance_ = Eigen::Matrix3d::Identity();
  converged_ = false;
  nr_iterations_ = 0;
  const Eigen::Vector3d start = planarPose(guess);
  if (!start.allFinite()) {
    failure_ = "PointToLineRefinement: the guess is not finite";
    finish(output, Eigen::Vector3d::Zero());
    return;
  }
  // The matcher from the guess.
  Eigen::Vector3d matched = start;
  bool matcher_converged = false;
  std::string matcher_failure;
  if (matcher_) {
    matcher_->setInputSource(input_);
    matcher_->setInputTarget(target_);
    PointCloudSource aligned;
    matcher_->align(aligned, guess);
    const RegistrationOutcome outcome = outcomeOf(*matcher_);
    matcher_converged = outcome.converged;
    if (matcher_converged) {
      matched = outcome.pose;
      if (outcome.covariance) covariance_ = *outcome.covariance;
    } else {
      matcher_failure = outcome.failure;
    }
  }
  // The two refinements; the guess's wins a tie.
  try {
    if (!lines_) lines_.emplace(planarPoints(*target_), lines_config_);
    std::vector<Eigen::Vector2d> points;
    points.reserve(input_->size());
    for (const PointSource& p : input_->points) {
      const Eigen::Vector2d q(p.x, p.y);
      if (q.allFinite() && q.norm() <= config_.max_range) points.push_back(q);
    }
    const Refinement from_guess = refineScan(*lines_, points, start, config_);
    const Refinement from_match =
        matcher_converged ? refineScan(*lines_, points, matched, config_) : Refinement();
    nr_iterations_ = static_cast<int>(from_guess.iterations + from_match.iterations);
    if (from_guess.converged && (!from_match.converged || from_guess.inliers >= from_match.inliers)) {
      refinement_ = from_guess;
      from_guess_ = true;
    } else if (from_match.converged) {
      refinement_ = from_match;
    } else {
      refinement_failure_ = matcher_converged ? from_match.message : from_guess.message;
    }
  } catch (const std::exception& e) {  // a parameter out of range
    refinement_failure_ = e.what();
  }
  if (refinement_.converged) {
    converged_ = true;
    covariance_ = refinement_.covariance;
    finish(output, refinement_.pose);
    return;
  }
  converged_ = matcher_converged;
  if (!converged_)
    failure_ = (matcher_ ? matcher_failure + "; " : std::string()) + refinement_failure_;
  finish(output, matched);
}

}  // namespace polarscan
