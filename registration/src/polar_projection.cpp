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

/** \brief Pass 1 of resampleScan, branch-free so that it vectorises: for each pair (i - 1, i) of consecutive
  * current readings, the reference beams first[i]..last[i] it covers (none: first > last), its nearer-bearing
  * end (start_index, start_range), the range slope per beam and its flag. max_span [beams]: pairs farther
  * apart lie across the blind sector. */
void coverPairs(std::size_t n, int m, float max_span, const int* seg, const float* index, const float* range,
                int* __restrict first, int* __restrict last, int* __restrict flag, float* __restrict start_index,
                float* __restrict start_range, float* __restrict slope) {
  const float beams = static_cast<float>(m);
  for (std::size_t i = 1; i < n; ++i) {
    const float a = index[i - 1], b = index[i];
    const float ra = range[i - 1], rb = range[i];
    const bool occluded = b < a;  // the surface is seen from behind
    const float t0 = std::min(a, b), t1 = std::max(a, b);
    const float r0 = occluded ? rb : ra, r1 = occluded ? ra : rb;
    const float span = t1 - t0;
    const bool joined = (seg[i] != 0) & (seg[i] == seg[i - 1]) & !(span > max_span);
    // A reading that projects onto a reference bearing up to rounding still covers it. The bounds are
    // clamped to [-1, m] (NaN to -1) before the integer ceil / floor, which covers the same beams.
    float lo = t0 - kOnBearing, hi = t1 + kOnBearing;
    lo = std::min(beams, std::max(-1.0f, lo));
    hi = std::min(beams, std::max(-1.0f, hi));
    const int lo_int = static_cast<int>(lo), hi_int = static_cast<int>(hi);
    const int j0 = lo_int + (lo > static_cast<float>(lo_int) ? 1 : 0);
    const int j1 = hi_int - (hi < static_cast<float>(hi_int) ? 1 : 0);
    first[i] = joined ? (j0 > 0 ? j0 : 0) : 1;
    last[i] = joined ? (j1 < m - 1 ? j1 : m - 1) : 0;
    flag[i] = occluded ? int{ResampledScan::kOccluded} : 0;
    start_index[i] = t0;
    start_range[i] = r0;
    const float q = (r1 - r0) / (span > 0.0f ? span : 1.0f);
    slope[i] = span > 0.0f ? q : 0.0f;
  }
}

}  // namespace

void resampleScan(const PreprocessedScan& current, const ProjectedScan& projected, const ScanGeometry& reference,
                  ResampledScan& out) {
  const int m = static_cast<int>(reference.beam_count);
  out.range.assign(reference.beam_count, std::numeric_limits<float>::infinity());
  out.flags.assign(reference.beam_count, ResampledScan::kEmpty);
  const std::size_t n = current.range.size();
  if (n < 2) return;
  ResampledScan::PairSpans& p = out.pairs;  // entry i: the pair (i - 1, i); entry 0 unused
  p.first.resize(n);
  p.last.resize(n);
  p.flag.resize(n);
  p.start_index.resize(n);
  p.start_range.resize(n);
  p.slope.resize(n);
  coverPairs(n, m, static_cast<float>(M_PI / reference.angle_increment), current.segment.data(),
             projected.index.data(), projected.range.data(), p.first.data(), p.last.data(), p.flag.data(),
             p.start_index.data(), p.start_range.data(), p.slope.data());
  // Pass 2: linear interpolation onto the covered beams; z-buffer, the nearest surface wins.
  float* out_range = out.range.data();
  std::uint8_t* out_flags = out.flags.data();
  for (std::size_t i = 1; i < n; ++i) {
    const float t0 = p.start_index[i], r0 = p.start_range[i], dr = p.slope[i];
    const std::uint8_t f = static_cast<std::uint8_t>(p.flag[i]);
    for (int j = p.first[i], last = p.last[i]; j <= last; ++j) {
      const float rj = r0 + dr * (static_cast<float>(j) - t0);
      const bool nearer = rj < out_range[j];
      out_range[j] = nearer ? rj : out_range[j];
      out_flags[j] = nearer ? f : out_flags[j];
    }
  }
}

}  // namespace polarscan
