#include <polarscan/registration/psm_translation_step.h>

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <polarscan/registration/symmetric_2x2.h>

namespace polarscan {

TranslationStep estimateTranslation(const PreprocessedScan& reference, const BeamTable& reference_beams,
                                    const ResampledScan& current, const ResidualSelection& selection,
                                    const std::vector<Eigen::Vector2f>* normals, const Eigen::Vector2d& position) {
  TranslationStep step;
  // Upper triangle of H^T W H and H^T W e, accumulated by hand (this loop runs every other iteration).
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, b0 = 0, b1 = 0, b2 = 0;
  const std::size_t n = reference.range.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!reference.valid[j] || current.flags[j] != 0) continue;
    ++step.common;
    const float dr = reference.range[j] - current.range[j];
    if (!selection.usable(true, 0, current.range[j], dr)) continue;
    ++step.used;
    const double w = selection.weight(dr);
    const double ux = reference_beams.cos[j], uy = reference_beams.sin[j];
    double h0 = ux, h1 = uy, h2 = 0.0, e = dr;
    if (normals) {
      // Perpendicular distance (n . u) dr = n . (dt + dtheta perp(p - t)), p the reference point.
      const Eigen::Vector2f& nrm = (*normals)[j];
      const double incidence = nrm.x() * ux + nrm.y() * uy;
      const double lx = reference.range[j] * ux - position.x(), ly = reference.range[j] * uy - position.y();
      if (std::abs(incidence) >= kMinIncidenceCosine) {
        h0 = nrm.x();
        h1 = nrm.y();
        e = dr * incidence;
      }
      h2 = h0 * -ly + h1 * lx;
    }
    const double w0 = w * h0, w1 = w * h1, w2 = w * h2;
    a00 += w0 * h0;
    a01 += w0 * h1;
    a02 += w0 * h2;
    a11 += w1 * h1;
    a12 += w1 * h2;
    a22 += w2 * h2;
    b0 += w0 * e;
    b1 += w1 * e;
    b2 += w2 * e;
  }
  Eigen::Matrix3d a;
  a << a00, a01, a02, a01, a11, a12, a02, a12, a22;
  const Eigen::Vector3d b(b0, b1, b2);
  if (step.used == 0) return step;
  step.condition = eigenvalueRatio(a(0, 0), a(0, 1), a(1, 1));
  if (normals) {
    const Eigen::Vector3d x = a.ldlt().solve(b);
    if (!(a.determinant() > 0.0)) return step;
    step.correction = x.head<2>();
    step.rotation = x.z();
    return step;
  }
  const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1);
  if (!(det > 0.0)) return step;
  step.correction = Eigen::Vector2d((a(1, 1) * b(0) - a(0, 1) * b(1)) / det, (a(0, 0) * b(1) - a(0, 1) * b(0)) / det);
  return step;
}

}  // namespace polarscan
