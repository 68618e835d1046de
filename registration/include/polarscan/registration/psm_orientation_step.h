#pragma once

#include <cstddef>
#include <vector>

#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/psm_config.h>

namespace polarscan {

/** \brief Ranges of one scan on the reference bearings in the form the orientation search reads:
  * `range[j]` (any finite value where unusable) and `mask[j]` = 1 where usable, else 0.
  */
struct MaskedRanges {
  std::vector<float> range;
  std::vector<float> mask;
  /** \brief Reference scan only: dr/dj, the central difference (r[j+1] - r[j-1]) / 2 [m per beam] where
    * j - 1, j, j + 1 lie on one segment, else 0. */
  std::vector<float> slope;
};

/** \brief Fills `out.slope` from a preprocessed reference scan. */
void computeRangeSlopes(const PreprocessedScan& reference, MaskedRanges& out);

/** \brief Settings of one orientation search. */
struct OrientationSearchOptions {
  int window = 20;                   ///< half-width of the searched shifts [beams]
  std::size_t min_common = 40;       ///< fewest common bearings for a shift to count
  PsmOrientationRefinement refinement = PsmOrientationRefinement::kLeastSquares;
  double min_curvature = 1e-4;       ///< [m] kParabola: smallest curvature e(d-1) + e(d+1) - 2 e(d) refined
  double max_error = 1.0;            ///< [m] kLeastSquares: larger differences are left out
  double weighting_factor = 0.49;    ///< [m^2] kLeastSquares: C of the weights C / (dr^2 + C)
};

/** \brief Result of the orientation search (psm-reference.md, One iteration 3). */
struct OrientationStep {
  /** \brief False when no shift had min_common common bearings. */
  bool found = false;
  /** \brief Rotation correction [beams of the reference grid]: the best shift plus the parabolic offset. */
  double shift = 0.0;
  /** \brief The best whole shift lies on the edge of the searched window. */
  bool at_edge = false;
  /** \brief Mean |r_cur[i] - r_ref[i + d]| at the best whole shift d [m]. */
  double error = 0.0;
  /** \brief A second, distinct minimum of e(d) that the data cannot tell from the best (see
    * searchOrientation): true when one was found. */
  bool has_rival = false;
  /** \brief The rival's whole shift [beams of the reference grid]; 0 without one. */
  double rival_shift = 0.0;
  /** \brief e at the rival minus e at the best shift [m], and the margin it was within [m]. */
  double rival_gap = 0.0, rival_margin = 0.0;
};

/** \brief Buffers of the orientation search, kept between calls. */
struct OrientationScratch {
  std::vector<double> errors;
  /** \brief Per shift: the standard error of e(d), sd(|dr|) / sqrt(common bearings) [m]. */
  std::vector<double> standard_errors;
  MaskedRanges coarse_reference;
  MaskedRanges coarse_current;
};

/** \brief For every shift d in [-window, window]: e(d) = mean |r_cur[i] - r_ref[i + d]| over the bearings
  * usable in both; shifts with fewer than `min_common` such bearings are skipped. A minimum inside the
  * window is refined by a fraction of a beam (options.refinement) when the offset is under one beam.
  * Windows wider than 8 strides on grids of more than 512 beams are searched coarse to fine: every
  * stride-th shift on every stride-th bearing (stride = min(window / 8, beams / 256)), then every shift
  * within one stride of the coarse minimum on all bearings.
  *
  * Rivals: a local minimum d2 of e (on the coarse shifts when searched coarse to fine) is a rival of the best
  * shift d1 when the data cannot order them, e(d2) - e(d1) < m, yet a ridge separates them, max e between
  * them - e(d2) > m, with m = z sqrt(se(d1)^2 + se(d2)^2), se the standard error of each mean and z = 2.576
  * (99 %, two-sided). The nearest-scoring rival is reported.
  */
OrientationStep searchOrientation(const MaskedRanges& reference, const MaskedRanges& current,
                                  const OrientationSearchOptions& options, OrientationScratch& scratch);

}  // namespace polarscan
