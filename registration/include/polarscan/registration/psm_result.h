#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

namespace polarscan {

/** \brief Why a Polar Scan Matching run did not converge. */
enum class PsmFailure {
  kNone,                  ///< converged
  kInvalidInput,          ///< no source/target, a cloud off the scan model, a non-finite guess, a bad parameter
  kTooFewValidBearings,   ///< a scan, or the overlap of the two, has fewer than min_valid_points usable bearings
  kSingularTranslation,   ///< the translation is not observable (featureless corridor, one wall only)
  kNoOrientationOverlap,  ///< no shift of the orientation search has min_valid_points common bearings
  kDiverged,              ///< fewer than min_valid_points bearings agree within max_error, or a step exceeded it
  kMaxIterations,         ///< the stop rule did not hold within max_iterations (only with failure_after_max_iterations)
  kOutsideMotionBound,    ///< the match ended farther from the guess than max_motion_translation / _rotation
  kAmbiguousOrientation,  ///< two rotations of the orientation search fit equally well, at different poses
};

/** \brief Short name of a failure ("none", "invalid-input", ...), stable for logs and JSON. */
const char* psmFailureName(PsmFailure failure);

/** \brief The outcome of one match: the pose of the current sensor in the reference frame
  * (p_ref = R(theta) p_cur + t) and how far it can be trusted.
  */
struct PsmResult {
  /** \brief (x [m], y [m], theta [rad]); always finite: the last finite estimate, or the guess. */
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  bool converged = false;
  PsmFailure failure = PsmFailure::kInvalidInput;
  /** \brief Human-readable reason when not converged, empty otherwise. */
  std::string message = "no match was run";
  /** \brief Iterations run (orientation and translation steps together). */
  int iterations = 0;
  /** \brief Mean |r_ref - r_cur| over the bearings the final translation step may use [m]; NaN if none. */
  double mean_residual = 0.0;
  /** \brief Bearings used by the final residual and covariance. */
  std::size_t used_bearings = 0;
  /** \brief Covariance of (x, y, theta) [m^2, m^2, rad^2 and mixed]; see PolarScanMatcher. */
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

}  // namespace polarscan
