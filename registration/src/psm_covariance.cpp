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
  const float span2 = static_cast<float>(span * span);
  for (long j = 0; j < n; ++j) {
    const int seg = reference.segment[static_cast<std::size_t>(j)];
    if (seg == 0) continue;
    long lo = j, hi = j;
    const auto inSegment = [&](long k) { return k >= 0 && k < n && reference.segment[static_cast<std::size_t>(k)] == seg; };
    while (hi - lo < 2 * kMaxNormalHalfWidth && (inSegment(lo - 1) || inSegment(hi + 1)) &&
           (hi - lo < 2 ||
            (beamPoint(reference, reference_beams, hi) - beamPoint(reference, reference_beams, lo)).squaredNorm() < span2)) {
      if (inSegment(lo - 1)) --lo;
      if (inSegment(hi + 1)) ++hi;
    }
    if (hi - lo < 2) continue;
    const Eigen::Matrix<double, 5, 1> m =
        prefix[static_cast<std::size_t>(hi + 1)] - prefix[static_cast<std::size_t>(lo)];
    const double count = static_cast<double>(hi - lo + 1);
    const double mx = m(0) / count, my = m(1) / count;
    const double sxx = m(2) / count - mx * mx, sxy = m(3) / count - mx * my, syy = m(4) / count - my * my;
    const double direction = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // principal axis of the neighbours
    normals[static_cast<std::size_t>(j)] =
        Eigen::Vector2f(static_cast<float>(-std::sin(direction)), static_cast<float>(std::cos(direction)));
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
