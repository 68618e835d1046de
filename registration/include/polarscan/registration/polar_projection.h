#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/registration/polar_preprocessing.h>

namespace polarscan {

/** \brief cos and sin of every bearing of a grid, computed once per grid. */
struct BeamTable {
  ScanGeometry geometry;
  std::vector<float> cos;
  std::vector<float> sin;

  /** \brief Fills the table for `g` (no work when it already holds `g`). */
  void build(const ScanGeometry& g);
};

/** \brief atan2(y, x) [rad] to within 1e-6 rad (Abramowitz & Stegun 4.4.49), for the projection loop. */
float fastAtan2(float y, float x);

/** \brief The current scan projected into the reference frame, Eqs. (1)-(2).
  *
  * For every current beam: its range r' from the reference sensor and its bearing as a fractional index
  * of the reference grid, (phi' - angle_min) / angle_increment, with the atan2 cut placed in the middle of
  * the reference's blind sector so it never splits the field of view.
  */
struct ProjectedScan {
  std::vector<float> range;
  std::vector<float> index;
};

/** \brief Eqs. (1)-(2) for pose (x [m], y [m], theta [rad]) of the current sensor in the reference frame.
  * `current_beams` must hold the current scan's grid.
  */
void projectScan(const PreprocessedScan& current, const BeamTable& current_beams, const Eigen::Vector3d& pose,
                 const ScanGeometry& reference, ProjectedScan& out);

/** \brief The projected current scan on the reference bearings (psm-reference.md, One iteration 2). */
struct ResampledScan {
  /** \brief Interpolated range [m] per reference beam; +infinity where nothing was written. */
  std::vector<float> range;
  /** \brief Per reference beam: kEmpty (nothing projected here), kOccluded (nearest value comes from a
    * surface seen from behind: it hides farther values but is not used), or 0 (usable). */
  std::vector<std::uint8_t> flags;
  static constexpr std::uint8_t kEmpty = 1;
  static constexpr std::uint8_t kOccluded = 2;
};

/** \brief Linear interpolation of consecutive projected readings of one segment onto every reference
  * bearing between them, nearest value winning (z-buffer); pairs with reversed bearing order are written
  * as occluded. Pairs more than half a turn apart (across the blind sector) are skipped.
  */
void resampleScan(const PreprocessedScan& current, const ProjectedScan& projected, const ScanGeometry& reference,
                  ResampledScan& out);

}  // namespace polarscan
