#include <polarscan/registration/psm_orientation_step.h>

#include <cmath>
#include <algorithm>
#include <limits>

namespace polarscan {

namespace {

/** Coarse pass: bearings kept (about), and shifts per stride needed before it is worth it. */
constexpr long kCoarseBearings = 256;
constexpr long kCoarseShiftsPerStride = 8;

/** \brief Two-sided 99 % quantile of the standard normal: the z of the rival margin. */
constexpr double kRivalZ = 2.576;

/** \brief Sum of |cur[i] - ref[i + d]|, of its square and count over the bearings usable in both.
  * (This file is compiled with reassociable float math so that these sums vectorise.) */
void shiftError(const MaskedRanges& reference, const MaskedRanges& current, long d, float& sum, float& square_sum,
                float& count) {
  const long n = static_cast<long>(reference.range.size());
  const long lo = d < 0 ? -d : 0;
  const long hi = d > 0 ? n - d : n;
  const float* cr = current.range.data();
  const float* cm = current.mask.data();
  const float* rr = reference.range.data() + d;
  const float* rm = reference.mask.data() + d;
  float s = 0.0f, s2 = 0.0f, c = 0.0f;
  for (long i = lo; i < hi; ++i) {
    const float m = cm[i] * rm[i];
    const float e = m * std::abs(cr[i] - rr[i]);
    s += e;
    s2 += e * e;
    c += m;
  }
  sum = s;
  square_sum = s2;
  count = c;
}

/** \brief The best shift d in [from, to] of arrays holding every `scale`-th bearing; e(d) is stored in
  * errors[d * scale + w], its standard error in standard_errors[d * scale + w], and it counts as scale times
  * its bearings. Returns the index into errors, or -1. */
long bestShift(const MaskedRanges& reference, const MaskedRanges& current, long from, long to, long scale, long w,
               std::size_t min_common, std::vector<double>& errors, std::vector<double>& standard_errors) {
  long best = -1;
  for (long d = from; d <= to; ++d) {
    float sum = 0.0f, square_sum = 0.0f, count = 0.0f;
    shiftError(reference, current, d, sum, square_sum, count);
    if (count <= 0.0f || count * static_cast<float>(scale) < static_cast<float>(min_common)) continue;
    const std::size_t k = static_cast<std::size_t>(d * scale + w);
    const double n = static_cast<double>(count), mean = static_cast<double>(sum) / n;
    errors[k] = mean;
    standard_errors[k] = std::sqrt(std::max(0.0, static_cast<double>(square_sum) / n - mean * mean) / n);
    if (best < 0 || errors[k] < errors[static_cast<std::size_t>(best)]) best = static_cast<long>(k);
  }
  return best;
}

/** \brief The rival of `best` among the shifts errors[k], k = best mod step (those searched): see
  * searchOrientation. Fills out's rival fields. */
void findRival(const std::vector<double>& errors, const std::vector<double>& standard_errors, long best, long step,
               OrientationStep& out) {
  const long size = static_cast<long>(errors.size());
  const auto e = [&](long k) { return errors[static_cast<std::size_t>(k)]; };
  const auto se = [&](long k) { return standard_errors[static_cast<std::size_t>(k)]; };
  for (long k = best % step; k < size; k += step) {
    if (k == best || !std::isfinite(e(k))) continue;
    const bool minimum = (k - step < 0 || !(e(k - step) < e(k))) && (k + step >= size || !(e(k + step) < e(k)));
    if (!minimum) continue;
    const double margin = kRivalZ * std::hypot(se(best), se(k));
    const double gap = e(k) - e(best);
    if (!(gap < margin) || (out.has_rival && gap >= out.rival_gap)) continue;
    double ridge = -std::numeric_limits<double>::infinity();  // a shift without overlap between: separated
    for (long j = std::min(k, best) + step; j < std::max(k, best); j += step)
      ridge = std::max(ridge, std::isfinite(e(j)) ? e(j) : std::numeric_limits<double>::infinity());
    if (!(ridge - e(k) > margin)) continue;  // the same basin as the best
    out.has_rival = true;
    out.rival_shift = static_cast<double>(k);  // an index here; searchOrientation makes it a shift
    out.rival_gap = gap;
    out.rival_margin = margin;
  }
}

/** \brief Every `stride`-th bearing of `in`. */
void decimate(const MaskedRanges& in, long stride, MaskedRanges& out) {
  const std::size_t n = (in.range.size() + static_cast<std::size_t>(stride) - 1) / static_cast<std::size_t>(stride);
  out.range.resize(n);
  out.mask.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.range[k] = in.range[k * static_cast<std::size_t>(stride)];
    out.mask[k] = in.mask[k * static_cast<std::size_t>(stride)];
  }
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
                                  const OrientationSearchOptions& options, OrientationScratch& scratch) {
  OrientationStep step;
  const long n = static_cast<long>(reference.range.size());
  const long w = std::min<long>(options.window, n - 1);
  std::vector<double>& errors = scratch.errors;
  std::vector<double>& standard_errors = scratch.standard_errors;
  errors.assign(static_cast<std::size_t>(2 * w + 1), std::numeric_limits<double>::infinity());
  standard_errors.assign(errors.size(), 0.0);
  // Wide windows on fine grids: first every stride-th shift on every stride-th bearing, then every
  // shift and bearing within one stride of the coarse minimum.
  const long stride = std::max(1L, std::min(w / kCoarseShiftsPerStride, n / kCoarseBearings));
  long best = -1;
  if (stride == 1) {
    best = bestShift(reference, current, -w, w, 1, w, options.min_common, errors, standard_errors);
    if (best >= 0) findRival(errors, standard_errors, best, 1, step);
  } else {
    decimate(reference, stride, scratch.coarse_reference);
    decimate(current, stride, scratch.coarse_current);
    const long coarse = bestShift(scratch.coarse_reference, scratch.coarse_current, -w / stride, w / stride, stride, w,
                                  options.min_common, errors, standard_errors);
    if (coarse >= 0) {
      findRival(errors, standard_errors, coarse, stride, step);
      const long centre = coarse - w;
      std::fill(errors.begin(), errors.end(), std::numeric_limits<double>::infinity());
      best = bestShift(reference, current, std::max(-w, centre - stride), std::min(w, centre + stride), 1, w,
                       options.min_common, errors, standard_errors);
    }
  }
  if (best < 0) return step;
  if (step.has_rival) step.rival_shift -= static_cast<double>(w);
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
