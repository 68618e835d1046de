#include <polarscan/registration/psm_translation_step.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <polarscan/registration/symmetric_2x2.h>

namespace polarscan {

namespace {

/** \brief The largest float f <= d: for every float x, (x > f) == (double(x) > d). */
float floatAtOrBelow(double d) {
  const float f = static_cast<float>(d);
  return static_cast<double>(f) > d ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

/** \brief The smallest float f >= d: for every float x, (x < f) == (double(x) < d). */
float floatAtOrAbove(double d) {
  const float f = static_cast<float>(d);
  return static_cast<double>(f) < d ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

ResidualBounds::ResidualBounds(const ResidualSelection& selection)
    : range_min(floatAtOrBelow(selection.range_min)),
      range_max(floatAtOrAbove(selection.range_max)),
      max_error(floatAtOrAbove(selection.max_error)) {}

void TranslationRows::build(const PreprocessedScan& reference, const BeamTable& reference_beams,
                            const std::vector<Eigen::Vector2f>* normals) {
  const std::size_t n = reference.range.size();
  valid = reference.valid;
  range.resize(n);
  for (auto* v : {&ux, &uy, &px, &py, &nx, &ny, &incidence}) v->resize(n);
  one.assign(n, 1.0);
  normal_row.assign(n, 0.0);
  has_normals = normals != nullptr;
  for (std::size_t j = 0; j < n; ++j) {
    range[j] = reference.valid[j] ? reference.range[j] : 0.0f;
    ux[j] = reference_beams.cos[j];
    uy[j] = reference_beams.sin[j];
    px[j] = range[j] * ux[j];
    py[j] = range[j] * uy[j];
    nx[j] = ux[j];
    ny[j] = uy[j];
    incidence[j] = 1.0;
    if (!normals) continue;
    const Eigen::Vector2f& nrm = (*normals)[j];
    const double c = nrm.x() * ux[j] + nrm.y() * uy[j];
    if (std::abs(c) >= kMinIncidenceCosine) {
      nx[j] = nrm.x();
      ny[j] = nrm.y();
      incidence[j] = c;
      normal_row[j] = 1.0;
    }
  }
}

double robustResidualScale(const TranslationRows& rows, const ResampledScan& current,
                           const ResidualSelection& selection, std::vector<float>& scratch, float at_most) {
  const ResidualBounds bounds(selection);
  const std::size_t n = rows.range.size();
  scratch.resize(n);
  std::size_t used = 0, small = 0;
  for (std::size_t j = 0; j < n; ++j) {  // branch-free compaction of the usable |dr|
    const float dr = rows.range[j] - current.range[j];
    scratch[used] = std::abs(dr);
    const bool use = bounds.usable(rows.valid[j], current.flags[j], current.range[j], dr);
    used += use;
    small += use & (std::abs(dr) <= at_most);
  }
  if (used == 0) return std::numeric_limits<double>::quiet_NaN();
  if (small > used / 2) return 1.4826 * static_cast<double>(at_most);  // the median (index used / 2) is <= at_most
  const auto middle = scratch.begin() + static_cast<long>(used / 2);
  std::nth_element(scratch.begin(), middle, scratch.begin() + static_cast<long>(used));
  return 1.4826 * static_cast<double>(*middle);
}

TranslationStep estimateTranslation(const TranslationRows& rows, const ResampledScan& current,
                                    const ResidualSelection& selection, bool use_normals,
                                    const Eigen::Vector2d& position, double min_condition) {
  TranslationStep step;
  use_normals = use_normals && rows.has_normals;
  const ResidualBounds bounds(selection);
  const double c = selection.weighting_factor;
  const std::size_t n = rows.range.size();
  const double* h0 = use_normals ? rows.nx.data() : rows.ux.data();
  const double* h1 = use_normals ? rows.ny.data() : rows.uy.data();
  const double* scale = use_normals ? rows.incidence.data() : rows.one.data();
  // With normal rows, a beam without a usable normal stays out, as it stays out of the covariance
  // (evaluateMatch): its range difference is no distance to a surface, and on real scans such beams (the
  // short segments of far walls at 1 deg) pulled the estimate along corridors.
  const double* enters = use_normals ? rows.normal_row.data() : rows.one.data();
  // Upper triangle of H^T W H and H^T W e. Branch-free over all beams (unused ones get weight 0) so that
  // the loop vectorises; with bearing rows the rotation column is computed but not used.
  WeightedOuterSum a;
  double b0 = 0, b1 = 0, b2 = 0;
  int common = 0, used = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const float r = current.range[j];
    const float dr = rows.range[j] - r;
    const bool both = (rows.valid[j] != 0) & (current.flags[j] == 0);
    const bool use = bounds.usable(rows.valid[j], current.flags[j], r, dr);
    common += both;
    used += use;
    const double d = use ? dr : 0.0f;
    const double w = c / (d * d + c) * (use ? enters[j] : 0.0);
    // Perpendicular distance (n . u) dr = n . (dt + dtheta perp(p - t)), p the reference point.
    const double e = d * scale[j];
    const double h2 = h0[j] * -(rows.py[j] - position.y()) + h1[j] * (rows.px[j] - position.x());
    a.add(w, h0[j], h1[j], h2);
    b0 += w * h0[j] * e;
    b1 += w * h1[j] * e;
    b2 += w * h2 * e;
  }
  step.common = static_cast<std::size_t>(common);
  step.used = static_cast<std::size_t>(used);
  if (step.used == 0) return step;
  step.condition = eigenvalueRatio(a.s00, a.s01, a.s11);
  if (step.condition > 0.0 && step.condition < min_condition) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen((Eigen::Matrix2d() << a.s00, a.s01, a.s01, a.s11).finished());
    const Eigen::Vector2d weak = eigen.eigenvectors().col(0);
    const double raise = min_condition * eigen.eigenvalues()(1) - eigen.eigenvalues()(0);
    a.s00 += raise * weak.x() * weak.x();
    a.s01 += raise * weak.x() * weak.y();
    a.s11 += raise * weak.y() * weak.y();
    step.damped = true;
  }
  if (use_normals) {
    const Eigen::Matrix3d system = a.matrix();
    const Eigen::Vector3d x = system.ldlt().solve(Eigen::Vector3d(b0, b1, b2));
    if (!(system.determinant() > 0.0)) return step;
    step.correction = x.head<2>();
    step.rotation = x.z();
    return step;
  }
  const double det = a.s00 * a.s11 - a.s01 * a.s01;
  if (!(det > 0.0)) return step;
  step.correction = Eigen::Vector2d((a.s11 * b0 - a.s01 * b1) / det, (a.s00 * b1 - a.s01 * b0) / det);
  return step;
}

TranslationStep estimateTranslation(const PreprocessedScan& reference, const BeamTable& reference_beams,
                                    const ResampledScan& current, const ResidualSelection& selection,
                                    const std::vector<Eigen::Vector2f>* normals, const Eigen::Vector2d& position) {
  TranslationRows rows;
  rows.build(reference, reference_beams, normals);
  return estimateTranslation(rows, current, selection, normals != nullptr, position);
}

}  // namespace polarscan
