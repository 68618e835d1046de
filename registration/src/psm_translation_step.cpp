#include <polarscan/registration/psm_translation_step.h>

#include <cmath>

#include <polarscan/registration/symmetric_2x2.h>

namespace polarscan {

TranslationStep estimateTranslation(const PreprocessedScan& reference, const BeamTable& reference_beams,
                                    const ResampledScan& current, const ResidualSelection& selection,
                                    const std::vector<Eigen::Vector2f>* normals) {
  TranslationStep step;
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  const std::size_t n = reference.range.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!reference.valid[j] || current.flags[j] != 0) continue;
    ++step.common;
    const float dr = reference.range[j] - current.range[j];
    if (!selection.usable(true, 0, current.range[j], dr)) continue;
    ++step.used;
    const double w = selection.weight(dr);
    double c = reference_beams.cos[j], s = reference_beams.sin[j], e = dr;
    if (normals) {
      const Eigen::Vector2f& nrm = (*normals)[j];
      const float incidence = nrm.x() * reference_beams.cos[j] + nrm.y() * reference_beams.sin[j];
      if (std::abs(incidence) >= kMinIncidenceCosine) {  // perpendicular distance (n . u) dr = n . dt
        c = nrm.x();
        s = nrm.y();
        e = dr * incidence;
      }
    }
    a11 += w * c * c;
    a12 += w * c * s;
    a22 += w * s * s;
    b1 += w * c * e;
    b2 += w * s * e;
  }
  if (step.used == 0) return step;
  step.condition = eigenvalueRatio(a11, a12, a22);
  const double det = a11 * a22 - a12 * a12;
  if (!(det > 0.0)) return step;
  step.correction = Eigen::Vector2d((a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det);
  return step;
}

}  // namespace polarscan
