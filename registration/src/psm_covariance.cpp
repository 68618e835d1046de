#include <polarscan/registration/psm_covariance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>

#include <polarscan/registration/symmetric_2x2.h>

namespace polarscan {

namespace {

constexpr long kMaxNormalHalfWidth = 50;

}  // namespace

void estimateSurfaceNormals(const PreprocessedScan& reference, const BeamTable& reference_beams, double span,
                            std::vector<Eigen::Vector2f>& normals) {
  const std::size_t size = reference.range.size();
  const long n = static_cast<long>(size);
  normals.assign(size, Eigen::Vector2f::Zero());
  const int* segment = reference.segment.data();
  // The beams' points, and prefix sums of x, y, xx, xy, yy over segment readings, which make each
  // window's line fit O(1).
  // Scratch without zero-filling: every entry is written before it is read.
  const std::unique_ptr<float[]> px(new float[size]), py(new float[size]);
  for (std::size_t k = 0; k < size; ++k) {
    px[k] = reference.range[k] * reference_beams.cos[k];
    py[k] = reference.range[k] * reference_beams.sin[k];
  }
  const std::unique_ptr<double[]> prefix(new double[5 * (size + 1)]);
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
  std::fill(prefix.get(), prefix.get() + 5, 0.0);
  for (std::size_t k = 0; k < size; ++k) {
    if (segment[k] != 0) {
      const float x = px[k], y = py[k];
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
    }
    double* p = &prefix[5 * (k + 1)];
    p[0] = sx;
    p[1] = sy;
    p[2] = sxx;
    p[3] = sxy;
    p[4] = syy;
  }
  // Segment bounds per beam, then for each beam the smallest half-width h whose window
  // [max(j - h, first), min(j + h, last)] spans `span` (or reaches the segment or kMaxNormalHalfWidth).
  // The half-width of a neighbour is a good start, so the search is amortised O(1) per beam.
  const std::unique_ptr<long[]> first(new long[size]), last(new long[size]);
  for (long k = 0; k < n; ++k) first[k] = k > 0 && segment[k] == segment[k - 1] ? first[k - 1] : k;
  for (long k = n - 1; k >= 0; --k) last[k] = k + 1 < n && segment[k] == segment[k + 1] ? last[k + 1] : k;
  const float span2 = static_cast<float>(span * span);
  long h = 1;
  for (long j = 0; j < n; ++j) {
    if (segment[j] == 0) continue;
    const long f = first[j], l = last[j];
    const auto done = [&](long half) {
      const long lo = std::max(j - half, f), hi = std::min(j + half, l);
      if (half >= kMaxNormalHalfWidth || (lo == f && hi == l)) return true;
      if (hi - lo < 2) return false;
      const float dx = px[hi] - px[lo], dy = py[hi] - py[lo];
      return dx * dx + dy * dy >= span2;
    };
    h = (j > 0 && first[j - 1] == f) ? std::max(1L, h) : 1;
    while (!done(h)) ++h;
    while (h > 1 && done(h - 1)) --h;
    const long lo = std::max(j - h, f), hi = std::min(j + h, l);
    if (hi - lo < 2) continue;
    const double* upper = &prefix[5 * (hi + 1)];
    const double* lower = &prefix[5 * lo];
    const double count = static_cast<double>(hi - lo + 1);
    const double mx = (upper[0] - lower[0]) / count, my = (upper[1] - lower[1]) / count;
    const double cxx = (upper[2] - lower[2]) / count - mx * mx;
    const double cxy = (upper[3] - lower[3]) / count - mx * my;
    const double cyy = (upper[4] - lower[4]) / count - my * my;
    // The normal is the eigenvector of the smaller eigenvalue of [cxx cxy; cxy cyy] (no trigonometry).
    const double half_difference = 0.5 * (cxx - cyy);
    const double smallest = 0.5 * (cxx + cyy) - std::sqrt(half_difference * half_difference + cxy * cxy);
    const double ax = cxy, ay = smallest - cxx, bx = smallest - cyy, by = cxy;
    const bool use_a = ax * ax + ay * ay > bx * bx + by * by;
    const double nx = use_a ? ax : bx, ny = use_a ? ay : by;
    const double length = std::sqrt(nx * nx + ny * ny);
    if (!(length > 0.0)) continue;
    normals[static_cast<std::size_t>(j)] = Eigen::Vector2f(static_cast<float>(nx / length), static_cast<float>(ny / length));
  }
}

double residualCorrelationTime(const std::vector<double>& residuals, std::size_t lags) {
  const std::size_t n = residuals.size();
  double energy = 0.0;
  for (const double r : residuals) energy += r * r;
  if (!(energy > 0.0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k <= lags && k < n; ++k) {
    double lagged = 0.0;
    for (std::size_t j = k; j < n; ++j) lagged += residuals[j] * residuals[j - k];
    tau += 2.0 * std::max(0.0, lagged / energy);
  }
  return tau;
}

MatchQuality evaluateMatch(const TranslationRows& rows, const ResampledScan& current, const Eigen::Vector3d& pose,
                           const ResidualSelection& selection, double sigma_floor, std::size_t correlation_lags) {
  MatchQuality quality;
  std::vector<double> weighted_residuals(rows.range.size(), 0.0);
  // Branch-free over all beams (unused ones get weight 0) so that the loop vectorises.
  const ResidualBounds bounds(selection);
  const double c = selection.weighting_factor;
  double abs_sum = 0.0, weight_sum = 0.0, weighted_sq = 0.0;
  WeightedOuterSum information;
  int used = 0, normal_rows = 0;
  const std::size_t n = rows.range.size();
  for (std::size_t j = 0; j < n; ++j) {
    const float r = current.range[j];
    const float dr = rows.range[j] - r;
    const bool use = bounds.usable(rows.valid[j], current.flags[j], r, dr);
    used += use;
    const float d = use ? dr : 0.0f;
    abs_sum += std::abs(d);
    const double w = c / (static_cast<double>(d) * d + c) * (use ? 1.0 : 0.0);
    weight_sum += w;
    weighted_sq += w * d * d;
    weighted_residuals[j] = std::sqrt(w) * d;
    normal_rows += use & (rows.normal_row[j] != 0.0);
    const double wn = w * rows.normal_row[j];
    const double lever_x = rows.px[j] - pose.x(), lever_y = rows.py[j] - pose.y();
    const double h0 = rows.nx[j] / rows.incidence[j], h1 = rows.ny[j] / rows.incidence[j];
    const double h2 = (rows.nx[j] * -lever_y + rows.ny[j] * lever_x) / rows.incidence[j];
    information.add(wn, h0, h1, h2);
  }
  quality.used = static_cast<std::size_t>(used);
  const std::size_t rows_used = static_cast<std::size_t>(normal_rows);
  if (quality.used == 0) {
    quality.mean_residual = std::numeric_limits<double>::quiet_NaN();
    return quality;
  }
  quality.mean_residual = abs_sum / static_cast<double>(quality.used);
  quality.translation_condition = eigenvalueRatio(information.s00, information.s01, information.s11);
  if (rows_used < 3) return quality;
  const double dof = static_cast<double>(quality.used) / std::max(1.0, static_cast<double>(quality.used) - 3.0);
  quality.correlation_time = residualCorrelationTime(weighted_residuals, correlation_lags);
  const double sigma2 = std::max(sigma_floor * sigma_floor, quality.correlation_time * dof * weighted_sq / weight_sum);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information.matrix());
  const double largest = eig.eigenvalues().maxCoeff();
  if (!(largest > 0.0)) return quality;
  const Eigen::Vector3d inverse = eig.eigenvalues().cwiseMax(1e-9 * largest).cwiseInverse();
  quality.covariance = sigma2 * eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
  return quality;
}

MatchQuality evaluateMatch(const PreprocessedScan& reference, const BeamTable& reference_beams,
                           const std::vector<Eigen::Vector2f>& normals, const ResampledScan& current,
                           const Eigen::Vector3d& pose, const ResidualSelection& selection, double sigma_floor,
                           std::size_t correlation_lags) {
  TranslationRows rows;
  rows.build(reference, reference_beams, &normals);
  return evaluateMatch(rows, current, pose, selection, sigma_floor, correlation_lags);
}

}  // namespace polarscan
