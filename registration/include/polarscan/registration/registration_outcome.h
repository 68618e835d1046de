#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <pcl/registration/registration.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/registration/polar_scan_matching.h>

namespace polarscan {

/** \brief What a pcl::Registration reported after align(), for the registrations that run another inside
  * them (CorrelativeScanMatching, PointToLineRefinement, RobustScanMatching). */
struct RegistrationOutcome {
  /** \brief The final transformation as a planar pose (x [m], y [m], theta [rad]). */
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  /** \brief hasConverged() and a finite pose. */
  bool converged = false;
  /** \brief Why it failed: PolarScanMatching's message, else "<class name> did not converge"; empty when it
    * converged. */
  std::string failure;
  /** \brief PolarScanMatching's covariance of (x, y, theta) [m^2, rad^2] when it converged; none for other
    * registrations. */
  std::optional<Eigen::Matrix3d> covariance;
};

/** \brief The outcome of `registration`'s last align() (non-const: PCL's getFinalTransformation() is). */
template <typename PointSource, typename PointTarget>
RegistrationOutcome outcomeOf(pcl::Registration<PointSource, PointTarget, float>& registration) {
  RegistrationOutcome out;
  out.pose = planarPose(registration.getFinalTransformation());
  out.converged = registration.hasConverged() && out.pose.allFinite();
  const auto* psm = dynamic_cast<const PolarScanMatching<PointSource, PointTarget>*>(&registration);
  if (!out.converged)
    out.failure = psm ? psm->getFailureMessage() : registration.getClassName() + " did not converge";
  else if (psm)
    out.covariance = psm->getCovariance();
  return out;
}

}  // namespace polarscan
