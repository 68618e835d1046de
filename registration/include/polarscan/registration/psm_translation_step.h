#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>

namespace polarscan {

/** \brief Which bearings a translation step or the final evaluation may use, and how they are weighted. */
struct ResidualSelection {
  double range_min = 0.1;         ///< [m] projected ranges at or below are skipped
  double range_max = 10.0;        ///< [m] projected ranges at or beyond are skipped
  double max_error = 1.0;         ///< [m] bearings with |r_ref - r_cur| >= max_error are skipped
  double weighting_factor = 0.49; ///< C [m^2] of w = C / (dr^2 + C)

  /** \brief True when reference beam j and resampled value r (flags f) are usable with difference dr. */
  bool usable(bool reference_valid, std::uint8_t f, float r, float dr) const {
    return reference_valid && f == 0 && r > range_min && r < range_max && std::abs(dr) < max_error;
  }
  /** \brief w = C / (dr^2 + C). */
  double weight(double dr) const { return weighting_factor / (dr * dr + weighting_factor); }
};

/** \brief sum of w h h^T over rows h = (h0, h1, h2), accumulated by hand so that the loops vectorise. */
struct WeightedOuterSum {
  double s00 = 0, s01 = 0, s02 = 0, s11 = 0, s12 = 0, s22 = 0;

  void add(double w, double h0, double h1, double h2) {
    const double w0 = w * h0, w1 = w * h1, w2 = w * h2;
    s00 += w0 * h0;
    s01 += w0 * h1;
    s02 += w0 * h2;
    s11 += w1 * h1;
    s12 += w1 * h2;
    s22 += w2 * h2;
  }
  Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d m;
    m << s00, s01, s02, s01, s11, s12, s02, s12, s22;
    return m;
  }
};

/** \brief ResidualSelection::usable in float for branch-free loops: bounds rounded outwards to floats so
  * that every comparison gives exactly the result of the double one. */
struct ResidualBounds {
  explicit ResidualBounds(const ResidualSelection& selection);
  bool usable(std::uint8_t reference_valid, std::uint8_t f, float r, float dr) const {
    return (reference_valid != 0) & (f == 0) & (r > range_min) & (r < range_max) & (std::abs(dr) < max_error);
  }
  float range_min, range_max, max_error;
};

/** \brief One weighted least-squares translation step, Eqs. (3)-(4). */
struct TranslationStep {
  /** \brief (dx, dy) [m] to add to the current position estimate; zero when the system is singular. */
  Eigen::Vector2d correction = Eigen::Vector2d::Zero();
  /** \brief Rotation correction [rad] (kSurfaceNormal only; 0 with Eq. (4)'s rows). */
  double rotation = 0.0;
  /** \brief Reference bearings where both scans have a usable reading (before the max_error test). */
  std::size_t common = 0;
  /** \brief Of those, the bearings within max_error (with surface-normal rows only those with a normal
    * enter the system). */
  std::size_t used = 0;
  /** \brief Smallest / largest eigenvalue of H^T W H (0 when nothing was used), before any damping. */
  double condition = 0.0;
  /** \brief True when the system was damped along its weak direction (condition < min_condition). */
  bool damped = false;
};

/** \brief The reference side of the translation step's rows, built once per reference scan (see
  * estimateTranslation): per beam the validity mask, range [m], beam direction u, reference point r u [m],
  * and the surface-normal row n with its right-hand-side factor n . u (u and 1 where there is no usable
  * normal).
  */
struct TranslationRows {
  std::vector<std::uint8_t> valid;
  std::vector<float> range;
  std::vector<double> ux, uy, px, py;
  std::vector<double> nx, ny, incidence;
  /** \brief 1 per beam: the right-hand-side factor of the bearing rows. */
  std::vector<double> one;
  /** \brief 1 where the beam has a usable normal (|n . u| >= kMinIncidenceCosine), else 0. */
  std::vector<double> normal_row;
  /** \brief False when built without normals (nx, ny, incidence then hold u and 1). */
  bool has_normals = false;

  /** \brief Fills the rows for `reference` (normals: one per beam, (0, 0) where unknown, or nullptr). */
  void build(const PreprocessedScan& reference, const BeamTable& reference_beams,
             const std::vector<Eigen::Vector2f>* normals);
};

/** \brief Robust scale of the range residuals: 1.4826 median |r_ref - r_cur| over the bearings `selection`
  * lets a translation step use [m] (the standard deviation for Gaussian residuals, unmoved by up to half of
  * them being outliers); NaN when no bearing is usable. `scratch` is a reused buffer. When more than half of
  * the usable |dr| are at most `at_most` [m], the median is not selected and 1.4826 at_most is returned
  * instead: an upper bound, so a caller that clamps the scale from below at that value or more gets the same
  * result without the selection (a converged match, whose residuals are its noise). */
double robustResidualScale(const TranslationRows& rows, const ResampledScan& current,
                           const ResidualSelection& selection, std::vector<float>& scratch,
                           float at_most = -std::numeric_limits<float>::infinity());

/** \brief estimateTranslation on prebuilt rows: the normal rows (with the rotation column about
  * `position`) when `use_normals` and the rows have them, else Eq. (4)'s bearing rows. When the translation
  * block's condition lies in (0, min_condition), its smallest eigenvalue is raised to min_condition times
  * the largest (Levenberg-Marquardt damping along the weak direction only: a corridor step then moves
  * little along the corridor instead of failing). */
TranslationStep estimateTranslation(const TranslationRows& rows, const ResampledScan& current,
                                    const ResidualSelection& selection, bool use_normals,
                                    const Eigen::Vector2d& position = Eigen::Vector2d::Zero(),
                                    double min_condition = 0.0);

/** \brief Solves H^T W H (dx, dy) = H^T W dr, dr_j = r_ref,j - r_cur,j, over the usable reference
  * bearings j, with the rows of Eq. (4) H_j = (cos phi_j, sin phi_j); or when `normals` is given (one per
  * reference beam, (0, 0) where unknown) the exact form in perpendicular distance over the bearings with a
  * normal, rows n_j and right-hand side (n_j . u_j) dr_j, together with the rotation about the current
  * sensor at `position` [m, reference frame], column n_j . perp(p_j - position) (see
  * PsmTranslationJacobian::kSurfaceNormal).
  */
TranslationStep estimateTranslation(const PreprocessedScan& reference, const BeamTable& reference_beams,
                                    const ResampledScan& current, const ResidualSelection& selection,
                                    const std::vector<Eigen::Vector2f>* normals = nullptr,
                                    const Eigen::Vector2d& position = Eigen::Vector2d::Zero());

/** \brief |n . u| below which a normal is too oblique to the beam for n / (n . u) (cos 80 deg). */
constexpr float kMinIncidenceCosine = 0.17364818f;

}  // namespace polarscan
