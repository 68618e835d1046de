#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/filters/curvature_function.h>

namespace polarscan {

/** \brief How a restoration target is filled in (Section 3.4). */
enum class Interpolation {
  kLinear,      ///< linear in the curvature function, Eq. (15), chain of Eqs. (16)-(18)
  kNearest,     ///< nearest neighbour in the curvature function (Section 3.4.2), same chain
  kPolynomial,  ///< cubic in the curvature function through g_{is-2,is-1,ie+1,ie+2}, Eqs. (19)-(20)
  kCartesian,   ///< linear in Cartesian coordinates, Eqs. (21)-(22)
};

/** \brief Parses "linear", "nearest", "polynomial", "cartesian"; throws std::invalid_argument naming
  * the value and the accepted ones. */
Interpolation parseInterpolation(const std::string& name);
/** \brief "linear", "nearest", "polynomial" or "cartesian". */
const char* toString(Interpolation interpolation);

/** \brief Eq. (15): g^res at `position` [beams] on the line through the two samples [rad]. The paper
  * places g_{is-1} at is-1 and g_{ie+1} at ie+1; we place each where its chord's middle is
  * (CurvatureSample), which makes the line exact on an arc the scan sweeps at a constant rate. The
  * difference g_right - g_left is wrapped to (-pi, pi] (the shorter turn). */
double linearCurvature(const CurvatureSample& left, const CurvatureSample& right, double position);

/** \brief Section 3.4.2: the direction of step k of the l + 1 steps from is-1 to ie+1 [rad]: g_left
  * while the step's middle k + 1/2 lies in the left half of the run (k + 1/2 <= (l + 1) / 2), else
  * g_right. The steps split evenly, so a corner hidden in the middle of the run comes back as a corner. */
double nearestCurvature(double g_left, double g_right, std::size_t k, std::size_t l);

/** \brief Eq. (20): the cubic a3 t^3 + a2 t^2 + a1 t + a0 through four samples (t_k, g_k), solved by
  * LU with partial pivoting (the Vandermonde matrix is never inverted). Returns (a3, a2, a1, a0).
  * Callers pass t relative to is - 1 to keep the matrix well conditioned at 1081 beams. */
Eigen::Vector4d fitCubic(const Eigen::Vector4d& t, const Eigen::Vector4d& g);

/** \brief Eqs. (21)-(22): point j on the segment from `left` (beam is-1) to `right` (beam ie+1). */
Eigen::Vector2d cartesianLinear(const Eigen::Vector2d& left, const Eigen::Vector2d& right, std::size_t j,
                                std::size_t is, std::size_t ie);

/** \brief Eqs. (16)-(18): rebuilds the l points of a target from restored curvature values.
  *
  * `steps` holds the l + 1 unit step directions (cos, sin) from is-1 to ie+1; point k is point k-1 moved by
  * the step along steps[k-1]. The paper's Eq. (17) steps along g^res_{k-1}; restoreRun evaluates
  * g^res at the step's middle, k - 1/2, where a chord of the surface is parallel to the tangent. The paper's step d / l_d makes the l-th point (beam ie) land where beam ie+1
  * is on a straight wall, one step short of the gaps there are (l + 1 gaps between is-1 and ie+1); we use
  * d / (l + 1), so a straight chain ends exactly on `right`. For curved g^res the chain's virtual end
  * (one step past ie) still misses `right`; the chain is then mapped by the similarity (rotation and
  * uniform scale about `left`) that sends its virtual end onto `right`, so the restored points join both
  * neighbours. Returns the distance between the virtual end and `right` before that correction [m].
  */
double reconstructChain(const Eigen::Vector2d& left, const Eigen::Vector2d& right, const Eigen::Vector2d* steps,
                        std::size_t l, Eigen::Vector2d* out);

/** \brief What restoreRun needs to know about the scan. */
struct RunContext {
  const ScanPoints& points;
  const CurvatureFunction& curvature;
  const ScanSegmentation& segmentation;
  /** \brief Per beam: 1 for a restoration target. */
  const std::vector<std::uint8_t>& is_target;
  /** \brief U of Eq. (10) [m], for backwardCurvature. */
  double length_tolerance;
  /** \brief Largest closure error of a chain, as a fraction of d (Eq. 16), before it is replaced by
    * kCartesian: a chain that misses ie+1 by much was built from curvature values of two different
    * surfaces (a person in front of a corner or a pillar), and closing it would bow it far off both. */
  double max_chain_closure;
};

/** \brief Result of restoring one run of targets. */
struct RunRestoration {
  /** \brief The interpolation actually used: kPolynomial falls back to kLinear without two usable
    * neighbours on each side (same segment as the anchor, returns, not targets) or when two of its four
    * samples share their place (a segment's last point); the curvature methods fall back to kCartesian
    * when an anchor has no curvature value (a one-point segment) or the chain's closure error exceeds
    * max_chain_closure * d (or is not finite). */
  Interpolation used = Interpolation::kLinear;
  /** \brief Distance of the chain's virtual end from point ie+1 before closing (see reconstructChain)
    * [m]; 0 for kCartesian. */
  double closure_error = 0.0;
};

/** \brief Restores beams is..ie from the anchors is-1 and ie+1, which must be returns and no targets.
  *
  * The curvature values on the left (g_{is-1}, and g_{is-2} for the polynomial) are backwardCurvature():
  * Eq. (11) looks forwards, and forwards from is-1 lies the end of its segment (or the turn into a door),
  * so g_{is-1} would span one or two points. On the right g_{ie+1}, g_{ie+2} of Eq. (11) look along the
  * static surface and are used as they are (forwardCurvature). A side without a backward value takes g
  * of Eq. (11). Every value sits at its chord's middle (CurvatureSample) and each step direction is
  * evaluated at the step's middle.
  * `out` receives ie - is + 1 points; `scratch` (the unit step directions) is reused to avoid allocations. */
RunRestoration restoreRun(const RunContext& context, std::size_t is, std::size_t ie, Interpolation method,
                          std::vector<Eigen::Vector2d>& scratch, Eigen::Vector2d* out);

}  // namespace polarscan
