#pragma once

#include <algorithm>
#include <cmath>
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

/** \brief atan2(y, x) [rad] to within 1e-6 rad (Abramowitz & Stegun 4.4.49), branch-free so that the
  * projection loop vectorises.
  */
inline float fastAtan2(float y, float x) {
  const float ax = std::abs(x);
  const float ay = std::abs(y);
  const float big = std::max(ax, ay);
  const float small = std::min(ax, ay);
  const float a = small / (big + 1e-30f);
  const float s = a * a;
  float p = 0.0028662257f;  // A&S 4.4.49 on [0, 1], |error| <= 2e-8 in exact arithmetic
  p = p * s - 0.0161657367f;
  p = p * s + 0.0429096138f;
  p = p * s - 0.0752896400f;
  p = p * s + 0.1065626393f;
  p = p * s - 0.1420889944f;
  p = p * s + 0.1999355085f;
  p = p * s - 0.3333314528f;
  float t = a + a * s * p;
  // Octant corrections as arithmetic on 0/1 selectors, so the compiler needs no branches.
  const float steep = ay > ax ? 1.0f : 0.0f;
  t += steep * (1.57079632679f - 2.0f * t);
  const float left = x < 0.0f ? 1.0f : 0.0f;
  t += left * (3.14159265359f - 2.0f * t);
  return std::copysign(t, y);
}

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

  /** \brief Working buffers of resampleScan, one entry per pair (i - 1, i) of current readings: the
    * reference beams first..last it covers (first > last when none), its nearer-bearing end (index,
    * range), the range slope per beam and the flag it writes. Kept between calls. */
  struct PairSpans {
    std::vector<int> first, last, flag;
    std::vector<float> start_index, start_range, slope;
  } pairs;
};

/** \brief Linear interpolation of consecutive projected readings of one segment onto every reference
  * bearing between them, nearest value winning (z-buffer); pairs with reversed bearing order are written
  * as occluded. Pairs more than half a turn apart (across the blind sector) are skipped.
  */
void resampleScan(const PreprocessedScan& current, const ProjectedScan& projected, const ScanGeometry& reference,
                  ResampledScan& out);

}  // namespace polarscan
