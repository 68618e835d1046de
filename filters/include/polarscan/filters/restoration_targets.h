#pragma once

#include <vector>

#include <polarscan/filters/curvature_function.h>

namespace polarscan {

/** \brief Why points were chosen as restoration target (Section 3.3). */
enum class TargetReason {
  kSegmentSize,        ///< a whole segment with c1 N <= l_i <= c2 N, Eq. (13)
  kCurvatureGradient,  ///< the run between two points with |theta| >= p inside another segment, Eq. (14)
  kMoved,              ///< returns another scan saw through (cross-scan detection, robust/moved_returns.h)
};

/** \brief "size", "gradient" or "moved". */
const char* toString(TargetReason reason);

/** \brief Beams first..last (inclusive) chosen as restoration target, and why. */
struct RestorationTarget {
  std::size_t first = 0;
  std::size_t last = 0;
  TargetReason reason = TargetReason::kSegmentSize;
};

/** \brief Parameters of the target search. */
struct TargetParameters {
  /** \brief c1 of Eq. (13) [fraction of N]; default 0.035 (Table A1); range [0, c2]. */
  double c1 = 0.035;
  /** \brief c2 of Eq. (13) [fraction of N]; default 0.062 (Table A1); range [c1, 1]. */
  double c2 = 0.062;
  /** \brief Gradient threshold p of Eq. (14) [rad]; default 30 deg; range (0, pi]. */
  double gradient_threshold = 30.0 * M_PI / 180.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The search of Table 3, with its flag logic corrected.
  *
  * A segment with c1 N <= l_i <= c2 N is a target (Eq. 13; N is the number of beams). Inside every
  * other segment, the gradient peaks |theta_j| >= p (Eq. 14) open and close runs alternately; a flag
  * starts FALSE in each segment. Table 3 as printed tests "X = TRUE" on line 7, so with X initialised
  * FALSE no run would ever open; we open on FALSE and close on TRUE. Since theta_j = g_{j+1} - g_j is the
  * turn between points j and j+1, a run opened at peak a and closed at peak b marks a+1..b (point a is
  * still on the static surface, b+1 is back on it; Table 3's a..b would also remove the anchor a).
  * Consecutive peak indices form one turn (a turn spread over several points, or a jump followed by the
  * turn back onto the wall); the run takes such a cluster in whole: it opens after the first index of an
  * opening cluster and closes at the last index of a closing one, so both anchors are static points. A run still open at the end of a segment is dropped (no anchor to restore it from),
  * and a flag never carries over into the next segment (Table 3 initialises it once, before all segments).
  *
  * Size bound (ours, from Appendix A): a target stands for a dynamic object, whose angular size
  * Appendix A bounds by theta_max = c2 N beams, so a gradient run is a target only if it has at most
  * c2 N points (the door of Figures 7-8 has 6 at N = 181). Without it any segment seen corner to
  * corner (a room's back wall, a corridor recess) would be replaced by a chord. A closing peak that
  * would make a wider run opens a new run instead (the wall before a door ends at a corner). Runs have
  * at least 2 points by construction (clusters are maximal), so no lower bound is needed; c1 N is not
  * applied (it would reject the paper's 6-point door, c1 N = 6.3).
  * Targets are returned in bearing order and never overlap.
  */
void findRestorationTargets(const ScanSegmentation& segmentation, const CurvatureFunction& curvature,
                            std::size_t beam_count, const TargetParameters& parameters,
                            std::vector<RestorationTarget>& targets);

}  // namespace polarscan
