#include <polarscan/registration/psm_orientation_step.h>

#include <cmath>
#include <algorithm>
#include <limits>

namespace polarscan {

namespace {

/** \brief Sum of |cur[i] - ref[i + d]| and count over the bearings usable in both (vectorisable). */
void shiftError(const MaskedRanges& reference, const MaskedRanges& current, long d, float& sum, float& count) {
  const long n = static_cast<long>(reference.range.size());
  const long lo = d < 0 ? -d : 0;
  const long hi = d > 0 ? n - d : n;
  const float* cr = current.range.data();
  const float* cm = current.mask.data();
  const float* rr = reference.range.data() + d;
  const float* rm = reference.mask.data() + d;
  float s = 0.0f, c = 0.0f;
  for (long i = lo; i < hi; ++i) {
    const float m = cm[i] * rm[i];
    s += m * std::abs(cr[i] - rr[i]);
    c += m;
  }
  sum = s;
  count = c;
}

/** \brief Parabola through e(d - 1), e(d), e(d + 1): the vertex offset, or 0 when not clearly convex. */
double parabolaOffset(const std::vector<double>& errors, std::size_t best, double min_curvature) {
  const double em = errors[best - 1], e0 = errors[best], ep = errors[best + 1];
  const double curvature = em + ep - 2.0 * e0;
  if (!(std::isfinite(curvature) && curvature > min_curvature && em > e0 && ep > e0)) return 0.0;
  return 0.5 * (em - ep) / curvature;
}

/** \brief Gauss-Newton offset: r_ref(i + d + delta) ~ r_ref[i + d] + slope[i + d] delta = r_cur[i]. */
double leastSquaresOffset(const MaskedRanges& reference, const MaskedRanges& current, long d,
                          const OrientationSearchOptions& options) {
  const long n = static_cast<long>(reference.range.size());
  const long lo = d < 0 ? -d : 0;
  const long hi = d > 0 ? n - d : n;
  const float max_error = static_cast<float>(options.max_error);
  const float c = static_cast<float>(options.weighting_factor);
  double num = 0.0, den = 0.0;
  for (long i = lo; i < hi; ++i) {
    const std::size_t j = static_cast<std::size_t>(i + d);
    const float g = reference.slope[j];
    const float dr = current.range[static_cast<std::size_t>(i)] - reference.range[j];
    if (current.mask[static_cast<std::size_t>(i)] == 0.0f || g == 0.0f || std::abs(dr) >= max_error) continue;
    const float w = c / (dr * dr + c);
    num += w * g * dr;
    den += w * g * g;
  }
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

void computeRangeSlopes(const PreprocessedScan& reference, MaskedRanges& out) {
  const std::size_t n = reference.range.size();
  out.slope.assign(n, 0.0f);
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const int seg = reference.segment[j];
    if (seg != 0 && reference.segment[j - 1] == seg && reference.segment[j + 1] == seg)
      out.slope[j] = 0.5f * (reference.range[j + 1] - reference.range[j - 1]);
  }
}

OrientationStep searchOrientation(const MaskedRanges& reference, const MaskedRanges& current,
                                  const OrientationSearchOptions& options, std::vector<double>& errors) {
  OrientationStep step;
  const long n = static_cast<long>(reference.range.size());
  const long w = std::min<long>(options.window, n - 1);
  const double none = std::numeric_limits<double>::infinity();
  errors.assign(static_cast<std::size_t>(2 * w + 1), none);
  long best = -1;
  for (long d = -w; d <= w; ++d) {
    float sum = 0.0f, count = 0.0f;
    shiftError(reference, current, d, sum, count);
    if (count < static_cast<float>(options.min_common) || count <= 0.0f) continue;
    const std::size_t k = static_cast<std::size_t>(d + w);
    errors[k] = static_cast<double>(sum) / static_cast<double>(count);
    if (best < 0 || errors[k] < errors[static_cast<std::size_t>(best)]) best = static_cast<long>(k);
  }
  if (best < 0) return step;
  step.found = true;
  step.error = errors[static_cast<std::size_t>(best)];
  step.shift = static_cast<double>(best - w);
  step.at_edge = best == 0 || best == 2 * w;
  if (!step.at_edge && options.refinement != PsmOrientationRefinement::kNone) {
    const double offset = options.refinement == PsmOrientationRefinement::kParabola
                              ? parabolaOffset(errors, static_cast<std::size_t>(best), options.min_curvature)
                              : leastSquaresOffset(reference, current, best - w, options);
    if (std::abs(offset) < 1.0) step.shift += offset;
  }
  return step;
}

}  // namespace polarscan
