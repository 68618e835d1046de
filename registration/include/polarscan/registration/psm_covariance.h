#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>
#include <polarscan/registration/psm_translation_step.h>

namespace polarscan {

/** \brief chi^2 with 3 degrees of freedom at 99 % [dimensionless]: a consistent covariance's 99 % ellipsoid
  * of (x, y, theta) holds an error with this squared Mahalanobis distance or less 99 times in 100. */
constexpr double kChiSquare3Dof99 = 11.345;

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
  /** \brief tau of residualCorrelationTime() for the final residuals (1: uncorrelated). */
  double correlation_time = 1.0;
};

/** \brief Integrated correlation time tau = 1 + 2 sum_{k=1..lags} max(0, rho_k) of a residual sequence in
  * bearing order (0 where unused), rho_k its lag-k autocorrelation: how many neighbouring residuals share one
  * error. The median filter (window w: lags up to w - 1) and the resampling between beams (one more) make
  * neighbouring residuals of a surface move together, so n correlated rows carry the information of n / tau
  * independent ones. 1 for a zero sequence. */
double residualCorrelationTime(const std::vector<double>& residuals, std::size_t lags);

/** \brief Residuals and covariance of the match at `pose`.
  *
  * The covariance is s^2 (J^T W J)^-1 with the exact form of the Jacobian that Eq. (4) approximates by
  * (cos phi, sin phi): a reference reading r on a surface with normal n, seen along u, changes by
  * dr = n . dp / (n . u) when the current scan moves by dp, so the row of (x, y, theta) is
  * (n_x, n_y, n . perp(p - t)) / (n . u). Grazing readings (|n . u| < cos 80 deg) and readings without a
  * normal are left out. s^2 is the weighted mean squared residual times the residuals' correlation time over
  * `correlation_lags` lags (residualCorrelationTime), at least `sigma_floor`^2. Unlike
  * Eq. (4)'s approximation, this Jacobian loses its along-corridor column in a featureless corridor, so its
  * translation condition detects the singular case and the covariance grows along the corridor.
  */
MatchQuality evaluateMatch(const TranslationRows& rows, const ResampledScan& current, const Eigen::Vector3d& pose,
                           const ResidualSelection& selection, double sigma_floor, std::size_t correlation_lags);

/** \brief evaluateMatch on rows built from `reference`, `reference_beams` and `normals`. */
MatchQuality evaluateMatch(const PreprocessedScan& reference, const BeamTable& reference_beams,
                           const std::vector<Eigen::Vector2f>& normals, const ResampledScan& current,
                           const Eigen::Vector3d& pose, const ResidualSelection& selection, double sigma_floor,
                           std::size_t correlation_lags);

}  // namespace polarscan
