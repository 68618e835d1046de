#include <polarscan/registration/psm_covariance.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include <polarscan/registration/symmetric_2x2.h>

namespace polarscan {

namespace {

constexpr long kMaxNormalHalfWidth = 50;

Eigen::Vector2f beamPoint(const PreprocessedScan& scan, const BeamTable& beams, long k) {
  const std::size_t i = static_cast<std::size_t>(k);
  return Eigen::Vector2f(scan.range[i] * beams.cos[i], scan.range[i] * beams.sin[i]);
}

}  // namespace

void estimateSurfaceNormals(const PreprocessedScan& reference, const BeamTable& reference_beams, double span,
                            std::vector<Eigen::Vector2f>& normals) {
  const long n = static_cast<long>(reference.range.size());
  normals.assign(reference.range.size(), Eigen::Vector2f::Zero());
  // Prefix sums of x, y, xx, xy, yy make each window's line fit O(1).
  std::vector<Eigen::Matrix<double, 5, 1>> prefix(reference.range.size() + 1, Eigen::Matrix<double, 5, 1>::Zero());
  for (long k = 0; k < n; ++k) {
    Eigen::Matrix<double, 5, 1> m = Eigen::Matrix<double, 5, 1>::Zero();
    if (reference.segment[static_cast<std::size_t>(k)] != 0) {
      const Eigen::Vector2f p = beamPoint(reference, reference_beams, k);
      m << p.x(), p.y(), p.x() * p.x(), p.x() * p.y(), p.y() * p.y();
    }
    prefix[static_cast<std::size_t>(k + 1)] = prefix[static_cast<std::size_t>(k)] + m;
  }
  // Segment bounds per beam, then for each beam the smallest half-width h whose window
  // [max(j - h, first), min(j + h, last)] spans `span` (or reaches the segment or kMaxNormalHalfWidth).
  // The half-width of a neighbour is a good start, so the search is amortised O(1) per beam.
  std::vector<long> first(reference.range.size()), last(reference.range.size());
  for (long k = 0; k < n; ++k)
    first[static_cast<std::size_t>(k)] =
        k > 0 && reference.segment[static_cast<std::size_t>(k)] == reference.segment[static_cast<std::size_t>(k - 1)]
            ? first[static_cast<std::size_t>(k - 1)]
            : k;
  for (long k = n - 1; k >= 0; --k)
    last[static_cast<std::size_t>(k)] =
        k + 1 < n && reference.segment[static_cast<std::size_t>(k)] == reference.segment[static_cast<std::size_t>(k + 1)]
            ? last[static_cast<std::size_t>(k + 1)]
            : k;
  const float span2 = static_cast<float>(span * span);
  long h = 1;
  for (long j = 0; j < n; ++j) {
    if (reference.segment[static_cast<std::size_t>(j)] == 0) continue;
    const long f = first[static_cast<std::size_t>(j)], l = last[static_cast<std::size_t>(j)];
    const auto done = [&](long half) {
      const long lo = std::max(j - half, f), hi = std::min(j + half, l);
      if (half >= kMaxNormalHalfWidth || (lo == f && hi == l)) return true;
      return hi - lo >= 2 &&
             (beamPoint(reference, reference_beams, hi) - beamPoint(reference, reference_beams, lo)).squaredNorm() >= span2;
    };
    h = (j > 0 && first[static_cast<std::size_t>(j - 1)] == f) ? std::max(1L, h) : 1;
    while (!done(h)) ++h;
    while (h > 1 && done(h - 1)) --h;
    const long lo = std::max(j - h, f), hi = std::min(j + h, l);
    if (hi - lo < 2) continue;
    const Eigen::Matrix<double, 5, 1> m =
        prefix[static_cast<std::size_t>(hi + 1)] - prefix[static_cast<std::size_t>(lo)];
    const double count = static_cast<double>(hi - lo + 1);
    const double mx = m(0) / count, my = m(1) / count;
    const double sxx = m(2) / count - mx * mx, sxy = m(3) / count - mx * my, syy = m(4) / count - my * my;
    // The normal is the eigenvector of the smaller eigenvalue of [sxx sxy; sxy syy] (no trigonometry).
    const double smallest = 0.5 * (sxx + syy) - std::hypot(0.5 * (sxx - syy), sxy);
    const Eigen::Vector2d a(sxy, smallest - sxx), b(smallest - syy, sxy);
    const Eigen::Vector2d normal = a.squaredNorm() > b.squaredNorm() ? a : b;
    const double length = normal.norm();
    if (!(length > 0.0)) continue;
    normals[static_cast<std::size_t>(j)] = (normal / length).cast<float>();
  }
}

MatchQuality evaluateMatch(const PreprocessedScan& reference, const BeamTable& reference_beams,
                           const std::vector<Eigen::Vector2f>& normals, const ResampledScan& current,
                           const Eigen::Vector3d& pose, const ResidualSelection& selection, double sigma_floor) {
  MatchQuality quality;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double abs_sum = 0.0, weight_sum = 0.0, weighted_sq = 0.0;
  std::size_t rows = 0;
  for (std::size_t j = 0; j < reference.range.size(); ++j) {
    const float dr = reference.range[j] - current.range[j];
    if (!selection.usable(reference.valid[j] != 0, current.flags[j], current.range[j], dr)) continue;
    ++quality.used;
    abs_sum += std::abs(dr);
    const double w = selection.weight(dr);
    weight_sum += w;
    weighted_sq += w * dr * dr;
    const Eigen::Vector2d nrm = normals[j].cast<double>();
    const Eigen::Vector2d u(reference_beams.cos[j], reference_beams.sin[j]);
    const double incidence = nrm.dot(u);
    if (std::abs(incidence) < kMinIncidenceCosine) continue;
    const Eigen::Vector2d lever = reference.range[j] * u - pose.head<2>();
    const Eigen::Vector3d h = Eigen::Vector3d(nrm.x(), nrm.y(), nrm.dot(Eigen::Vector2d(-lever.y(), lever.x()))) / incidence;
    information += w * h * h.transpose();
    ++rows;
  }
  if (quality.used == 0) {
    quality.mean_residual = std::numeric_limits<double>::quiet_NaN();
    return quality;
  }
  quality.mean_residual = abs_sum / static_cast<double>(quality.used);
  quality.translation_condition = eigenvalueRatio(information(0, 0), information(0, 1), information(1, 1));
  if (rows < 3) return quality;
  const double dof = static_cast<double>(quality.used) / std::max(1.0, static_cast<double>(quality.used) - 3.0);
  const double sigma2 = std::max(sigma_floor * sigma_floor, dof * weighted_sq / weight_sum);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double largest = eig.eigenvalues().maxCoeff();
  if (!(largest > 0.0)) return quality;
  const Eigen::Vector3d inverse = eig.eigenvalues().cwiseMax(1e-9 * largest).cwiseInverse();
  quality.covariance = sigma2 * eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
  return quality;
}

}  // namespace polarscan
