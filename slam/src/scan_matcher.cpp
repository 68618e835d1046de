#include <polarscan/slam/scan_matcher.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/registration/polar_scan_matching.h>

namespace polarscan {
namespace slam {

ScanMatcher::ScanMatcher(const ScanMatcherConfig& config) : config_(config) {
  if (config_.robust) robust_.reset(new RobustScanMatching<Point, Point>);
}

ScanMatcher::~ScanMatcher() = default;
ScanMatcher::ScanMatcher(ScanMatcher&&) noexcept = default;
ScanMatcher& ScanMatcher::operator=(ScanMatcher&&) noexcept = default;

void ScanMatcher::setReference(const PolarScan& reference) {
  if (robust_) {
    if (reference.geometry != resolved_for_) {
      auto psm = pcl::make_shared<PolarScanMatching<Point, Point>>();
      psm->setConfig(config_.psm);
      if (config_.sensor) psm->setSensorPreset(*config_.sensor);
      robust_->setMatcher(psm);
      robust_->setConfig(config_.robust_config);
      resolved_for_ = reference.geometry;
    }
    reference_cloud_.reset(new pcl::PointCloud<Point>);
    fromPolarScan(reference, *reference_cloud_);
    reference_geometry_ = reference.geometry;
    robust_->setTargetScanGeometry(reference.geometry);
    robust_->setInputTarget(reference_cloud_);
    return;
  }
  if (reference.geometry != resolved_for_) {
    psm_.setConfig(resolvePsmConfig(config_.psm, reference.geometry, config_.sensor));
    resolved_for_ = reference.geometry;
  }
  psm_.setReference(reference);
}

ScanMatch ScanMatcher::match(const PolarScan& current, const Pose2& guess) {
  ScanMatch out;
  out.pose = guess;
  if (!robust_) {
    if (!psm_.hasReference()) {
      out.message = "no reference scan";
      return out;
    }
    const PsmResult r = psm_.match(current, guess);
    out.converged = r.converged;
    out.message = r.message;
    out.covariance = r.covariance;
    out.mean_residual = r.mean_residual;
    out.used_bearings = r.used_bearings;
    if (r.converged) out.pose = r.pose;
    return out;
  }
  if (!reference_cloud_) {
    out.message = "no reference scan";
    return out;
  }
  pcl::PointCloud<Point>::Ptr source(new pcl::PointCloud<Point>);
  fromPolarScan(current, *source);
  robust_->setSourceScanGeometry(current.geometry);
  robust_->setInputSource(source);
  pcl::PointCloud<Point> aligned;
  robust_->align(aligned, planarTransform(guess));
  out.converged = robust_->hasConverged();
  out.message = robust_->getFailureMessage();
  out.covariance = robust_->getCovariance();
  const auto* psm = dynamic_cast<const PolarScanMatching<Point, Point>*>(robust_->getMatcher().get());
  out.mean_residual = psm->getMeanResidual();
  out.used_bearings = psm->getResult().used_bearings;
  if (out.converged) out.pose = planarPose(robust_->getFinalTransformation()).cast<double>();
  return out;
}

}  // namespace slam
}  // namespace polarscan
