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
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  const std::size_t n = reference.range.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!reference.valid[j] || current.flags[j] != 0) continue;
    ++step.common;
    const float dr = reference.range[j] - current.range[j];
    if (!selection.usable(true, 0, current.range[j], dr)) continue;
    ++step.used;
    const double w = selection.weight(dr);
    const double ux = reference_beams.cos[j], uy = reference_beams.sin[j];
    Eigen::Vector3d h(ux, uy, 0.0);
    double e = dr;
    if (normals) {
      // Perpendicular distance (n . u) dr = n . (dt + dtheta perp(p - t)), p the reference point.
      const Eigen::Vector2f& nrm = (*normals)[j];
      const double incidence = nrm.x() * ux + nrm.y() * uy;
      const double lx = reference.range[j] * ux - position.x(), ly = reference.range[j] * uy - position.y();
      if (std::abs(incidence) >= kMinIncidenceCosine) {
        h = Eigen::Vector3d(nrm.x(), nrm.y(), nrm.x() * -ly + nrm.y() * lx);
        e = dr * incidence;
      } else {
        h.z() = -ux * ly + uy * lx;
      }
    }
    a.noalias() += w * h * h.transpose();
    b += w * e * h;
  }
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
