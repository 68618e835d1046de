#pragma once

#include <cmath>
#include <exception>

#include <pcl/common/transforms.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/registration/finite_point_search.h>
#include <polarscan/registration/polar_scan_matching.h>

namespace polarscan {

template <typename PointSource, typename PointTarget>
PolarScanMatching<PointSource, PointTarget>::PolarScanMatching() {
  reg_name_ = "PolarScanMatching";
  max_iterations_ = config_.matching.max_iterations;
  tree_.reset(new FiniteTargetSearch<PointTarget>());
  result_.message = "align() has not run";
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::setInputTarget(const PointCloudTargetConstPtr& cloud) {
  target_changed_ = true;
  if (!cloud || cloud->empty()) {  // PCL would keep the previous target and align() on it
    target_.reset();
    rejectInput("target");
    return;
  }
  Base::setInputTarget(cloud);
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::setInputSource(
    const typename Base::PointCloudSourceConstPtr& cloud) {
  if (!cloud || cloud->empty()) {  // PCL would keep the previous source and align() on it
    input_.reset();
    rejectInput("source");
    return;
  }
  Base::setInputSource(cloud);
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::rejectInput(const std::string& what) {
  // align() then returns at once (no input), without touching the convergence state: set it here.
  result_ = PsmResult();
  result_.failure = PsmFailure::kInvalidInput;
  result_.message = "the " + what + " cloud is empty or missing (align() does nothing until a scan is set)";
  converged_ = false;
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::setScanGeometry(const ScanGeometry& geometry) {
  setSourceScanGeometry(geometry);
  setTargetScanGeometry(geometry);
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::setTargetScanGeometry(const ScanGeometry& geometry) {
  target_geometry_ = geometry;
  target_changed_ = true;
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::setConfig(const PsmConfig& config) {
  config_ = config;
  max_iterations_ = config.matching.max_iterations;
}

template <typename PointSource, typename PointTarget>
PsmConfig PolarScanMatching<PointSource, PointTarget>::getConfig() const {
  PsmConfig config = config_;
  config.matching.max_iterations = max_iterations_;
  return config;
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::prepareScans() {
  if (target_changed_) {
    target_reader_.read(*target_, target_geometry_, target_scan_, "target cloud");
    matcher_.setReference(target_scan_);
    target_changed_ = false;
  }
  matcher_.setConfig(resolvePsmConfig(getConfig(), target_scan_.geometry, sensor_preset_));
  source_reader_.read(*input_, source_geometry_, source_scan_, "source cloud");
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::computeTransformation(PointCloudSource& output,
                                                                        const Matrix4& guess) {
  const Eigen::Vector3d start = planarPose(guess);
  result_ = PsmResult();
  result_.pose = start.allFinite() ? start : Eigen::Vector3d::Zero();
  try {
    prepareScans();
  } catch (const std::exception& e) {  // ScanModelError, or std::invalid_argument from a parameter
    result_.failure = PsmFailure::kInvalidInput;
    result_.message = e.what();
    publish(output);
    return;
  }
  PolarScanMatcher::IterationCallback callback;
  if (update_visualizer_) {
    callback = [this](const Eigen::Vector3d& pose) {
      pcl::transformPointCloud(*input_, visualized_, planarTransform(pose));
      const pcl::Indices none;
      update_visualizer_(visualized_, none, *target_, none);
    };
  }
  result_ = matcher_.match(source_scan_, start, callback);
  publish(output);
}

template <typename PointSource, typename PointTarget>
void PolarScanMatching<PointSource, PointTarget>::publish(PointCloudSource& output) {
  final_transformation_ = planarTransform(result_.pose);
  transformation_ = final_transformation_;
  converged_ = result_.converged;
  nr_iterations_ = result_.iterations;
  pcl::transformPointCloud(output, output, final_transformation_);
}

}  // namespace polarscan
