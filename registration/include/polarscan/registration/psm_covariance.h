#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>
#include <polarscan/registration/psm_translation_step.h>

namespace polarscan {

/** \brief Unit surface normal at every reference beam: a line fitted to the beam's neighbours of the same
  * segment, widened until they span `span` metres (at most 100 beams in all); (0, 0) where fewer than
  * three readings are available.
  */
void estimateSurfaceNormals(const PreprocessedScan& reference, const BeamTable& reference_beams, double span,
                            std::vector<Eigen::Vector2f>& normals);

/** \brief How well the final match is determined. */
struct MatchQuality {
  /** \brief Mean |r_ref - r_cur| over the usable bearings [m]; NaN when none. */
  double mean_residual = 0.0;
  std::size_t used = 0;
  /** \brief Smallest / largest eigenvalue of the translation block of the information matrix. */
  double translation_condition = 0.0;
  /** \brief Covariance of (x, y, theta) [m^2, rad^2]; 1e6 * I when nothing could be evaluated. */
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e6;
};

/** \brief Residuals and covariance of the match at `pose`.
  *
  * The covariance is s^2 (J^T W J)^-1 with the exact form of the Jacobian that Eq. (4) approximates by
  * (cos phi, sin phi): a reference reading r on a surface with normal n, seen along u, changes by
  * dr = n . dp / (n . u) when the current scan moves by dp, so the row of (x, y, theta) is
  * (n_x, n_y, n . perp(p - t)) / (n . u). Grazing readings (|n . u| < cos 80 deg) and readings without a
  * normal are left out. s^2 is the weighted mean squared residual, at least `sigma_floor`^2. Unlike
  * Eq. (4)'s approximation, this Jacobian loses its along-corridor column in a featureless corridor, so its
  * translation condition detects the singular case and the covariance grows along the corridor.
  */
MatchQuality evaluateMatch(const TranslationRows& rows, const ResampledScan& current, const Eigen::Vector3d& pose,
                           const ResidualSelection& selection, double sigma_floor);

/** \brief evaluateMatch on rows built from `reference`, `reference_beams` and `normals`. */
MatchQuality evaluateMatch(const PreprocessedScan& reference, const BeamTable& reference_beams,
                           const std::vector<Eigen::Vector2f>& normals, const ResampledScan& current,
                           const Eigen::Vector3d& pose, const ResidualSelection& selection, double sigma_floor);

}  // namespace polarscan
