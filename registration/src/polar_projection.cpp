#include <polarscan/registration/polar_projection.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polarscan {

void BeamTable::build(const ScanGeometry& g) {
  if (g == geometry && cos.size() == g.beam_count) return;
  geometry = g;
  cos.resize(g.beam_count);
  sin.resize(g.beam_count);
  for (std::size_t i = 0; i < g.beam_count; ++i) {
    const double a = g.bearing(i);
    cos[i] = static_cast<float>(std::cos(a));
    sin[i] = static_cast<float>(std::sin(a));
  }
}

void projectScan(const PreprocessedScan& current, const BeamTable& current_beams, const Eigen::Vector3d& pose,
                 const ScanGeometry& reference, ProjectedScan& out) {
  const std::size_t n = current.range.size();
  out.range.resize(n);
  out.index.resize(n);
  // Work in a frame turned to the centre of the reference field of view: atan2's cut then lies in the
  // middle of the blind sector.
  const double half_fov = 0.5 * reference.fieldOfView();
  const double centre = reference.angle_min + half_fov;
  const double cc = std::cos(centre), sc = std::sin(centre);
  const float tx = static_cast<float>(cc * pose.x() + sc * pose.y());
  const float ty = static_cast<float>(-sc * pose.x() + cc * pose.y());
  const float ct = static_cast<float>(std::cos(pose.z() - centre));
  const float st = static_cast<float>(std::sin(pose.z() - centre));
  const float to_index = static_cast<float>(1.0 / reference.angle_increment);
  const float index_offset = static_cast<float>(half_fov / reference.angle_increment);
  const float* r = current.range.data();
  const float* c = current_beams.cos.data();
  const float* s = current_beams.sin.data();
  float* out_range = out.range.data();
  float* out_index = out.index.data();
  // Branch-free over all beams so the loop vectorises; invalid beams give values that are never read.
  for (std::size_t i = 0; i < n; ++i) {
    const float x = r[i] * c[i], y = r[i] * s[i];
    const float px = ct * x - st * y + tx;  // Eq. (1)
    const float py = st * x + ct * y + ty;
    out_range[i] = std::sqrt(px * px + py * py);
    out_index[i] = fastAtan2(py, px) * to_index + index_offset;  // Eq. (2)
  }
}

namespace {
constexpr float kOnBearing = 1e-3f;  ///< [beams]
}  // namespace

void resampleScan(const PreprocessedScan& current, const ProjectedScan& projected, const ScanGeometry& reference,
                  ResampledScan& out) {
  const long m = static_cast<long>(reference.beam_count);
  out.range.assign(reference.beam_count, std::numeric_limits<float>::infinity());
  out.flags.assign(reference.beam_count, ResampledScan::kEmpty);
  const float max_span = static_cast<float>(M_PI / reference.angle_increment);
  for (std::size_t i = 1; i < current.range.size(); ++i) {
    const int seg = current.segment[i];
    if (seg == 0 || seg != current.segment[i - 1]) continue;
    float t0 = projected.index[i - 1], t1 = projected.index[i];
    float r0 = projected.range[i - 1], r1 = projected.range[i];
    const bool occluded = t1 < t0;  // the surface is seen from behind
    if (occluded) {
      std::swap(t0, t1);
      std::swap(r0, r1);
    }
    const float span = t1 - t0;
    if (span > max_span) continue;
    // A reading that projects onto a reference bearing up to rounding still covers it.
    const long j0 = std::max(0L, static_cast<long>(std::ceil(t0 - kOnBearing)));
    const long j1 = std::min(m - 1, static_cast<long>(std::floor(t1 + kOnBearing)));
    const float slope = span > 0.0f ? (r1 - r0) / span : 0.0f;
    const std::uint8_t flag = occluded ? ResampledScan::kOccluded : 0;
    for (long j = j0; j <= j1; ++j) {
      const float rj = r0 + slope * (static_cast<float>(j) - t0);
      if (rj < out.range[static_cast<std::size_t>(j)]) {  // z-buffer: the nearest surface wins
        out.range[static_cast<std::size_t>(j)] = rj;
        out.flags[static_cast<std::size_t>(j)] = flag;
      }
    }
  }
}

}  // namespace polarscan
