#pragma once

#include <limits>
#include <vector>

#include <polarscan/common/angle.h>
#include <polarscan/filters/segmentation.h>

namespace polarscan {

/** \brief The direction of v, atan2(v.y, v.x), in (-pi, pi] [rad]; within 1e-15 rad of std::atan2 and
  * a few times faster (it runs once per beam in Eq. 11). Zero and non-finite vectors go to std::atan2. */
double directionAngle(const Eigen::Vector2d& v);

/** \brief The curvature function of a scan (Section 3.2), per beam. */
struct CurvatureFunction {
  /** \brief Maximum length v_i of Eq. (10) [points]; 0 where undefined (no return, one-point segment). */
  std::vector<int> maximum_length;
  /** \brief Curvature value g_i of Eq. (11) [rad, (-pi, pi]]; NaN where undefined. */
  std::vector<double> value;
  /** \brief Gradient theta_i = g_{i+1} - g_i of Eq. (12), wrapped to (-pi, pi] [rad]; 0 at the last point
    * of a segment and where undefined. */
  std::vector<double> gradient;
  /** \brief Path length from the first point of the point's segment [m]; the left side of Eq. (10). */
  std::vector<double> arc_length;
};

/** \brief Computes v_i, g_i and theta_i inside each segment.
  *
  * v_i (Eq. 10) is the largest q for which every chain i..i+k, k <= q, stays "straight": its path
  * length is below the chord length plus U. A breakpoint is a discontinuity, so the chain never leaves
  * the segment of i; at the last point of a segment g = g of the point before (the paper's
  * g_N = g_{N-1}). Eq. (11)'s sums telescope: g_i = atan2(y_{i+v} - y_i, x_{i+v} - x_i).
  * Runs in O(N): the chain end i + v_i never decreases with i (triangle inequality).
  * \param length_tolerance U [m]; > 0.
  * \param only when given (one flag per beam), v and g are computed at the flagged beams only, s over the
  *        segments that hold one, and theta nowhere: elsewhere v = 0, g = NaN, theta = 0 and s = 0. The
  *        restoration of given targets reads g beside its targets only. The flagged values are the same
  *        as those of the full function.
  * \throws std::invalid_argument for U out of range, or flags whose count is not the number of points.
  */
void computeCurvatureFunction(const ScanPoints& points, const ScanSegmentation& segmentation,
                              double length_tolerance, CurvatureFunction& out,
                              const std::vector<std::uint8_t>* only = nullptr);

/** \brief A curvature value and the place along the scan it describes.
  *
  * Eq. (11)'s g_i is the direction of the chord from point i to point i + v_i. On a smooth surface that
  * chord is parallel to the tangent near its middle, not at i: on an arc of 22 beams' chord (a wall 4 m
  * away curving with the scan at 1 deg, U = 1 cm) g_i leads the tangent at i by 11 deg. Section 3.4
  * interpolates g between the places the values describe, so each value carries its chord's middle.
  */
struct CurvatureSample {
  double value = std::numeric_limits<double>::quiet_NaN();  ///< g [rad, (-pi, pi]]; NaN where undefined
  double position = 0.0;                                     ///< middle of its chord [beams]
};

/** \brief g_i of Eq. (11) at the middle of its chord, i + v_i / 2 [beams]; at the last point of a segment
  * (g_N = g_{N-1}) the chord of point N-1. Value NaN where g_i is undefined. */
CurvatureSample forwardCurvature(const ScanSegmentation& segmentation, const CurvatureFunction& curvature,
                                 std::size_t i);

/** \brief The curvature value at point i seen from behind: Eq. (10) run backwards from i inside its
  * segment (the longest straight chain w..i), Eq. (11) over that chain, pointing forwards [rad], placed
  * at (w + i) / 2 [beams]. Value NaN when i has no predecessor in its segment. Where a segment ends, g_i of
  * Eq. (11) only spans the one or two points left before the end (g_N = g_{N-1}) and is noise; this is the
  * tangent of the static surface arriving at i. `curvature` must come from computeCurvatureFunction (its
  * arc_length).
  */
CurvatureSample backwardCurvature(const ScanPoints& points, const ScanSegmentation& segmentation,
                                  const CurvatureFunction& curvature, double length_tolerance, std::size_t i);

}  // namespace polarscan
