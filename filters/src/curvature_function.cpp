#include <polarscan/filters/curvature_function.h>

#include <limits>
#include <stdexcept>

namespace polarscan {

double directionAngle(const Eigen::Vector2d& v) {
  const double ax = std::abs(v.x());
  const double ay = std::abs(v.y());
  if (!(ax > 0.0 || ay > 0.0) || !std::isfinite(ax) || !std::isfinite(ay)) return std::atan2(v.y(), v.x());
  const bool steep = ay > ax;
  double t = steep ? ax / ay : ay / ax;  // [0, 1]
  double offset = 0.0;
  constexpr double kTan15 = 0.26794919243112270;  // tan(pi / 12)
  constexpr double kSqrt3 = 1.7320508075688772;
  if (t > kTan15) {  // atan t = pi/6 + atan((sqrt3 t - 1) / (sqrt3 + t)), the argument back in [-tan15, tan15]
    t = (kSqrt3 * t - 1.0) / (kSqrt3 + t);
    offset = M_PI / 6.0;
  }
  // Taylor series of atan to t^23: the next term is below 2e-16 for |t| <= tan 15 deg.
  static constexpr double kCoefficients[12] = {1.0,        -1.0 / 3,  1.0 / 5,  -1.0 / 7,  1.0 / 9,  -1.0 / 11,
                                               1.0 / 13, -1.0 / 15, 1.0 / 17, -1.0 / 19, 1.0 / 21, -1.0 / 23};
  const double t2 = t * t;
  double series = kCoefficients[11];
  for (int k = 10; k >= 0; --k) series = series * t2 + kCoefficients[k];
  double a = offset + t * series;
  if (steep) a = M_PI / 2.0 - a;
  if (v.x() < 0.0) a = M_PI - a;
  return v.y() < 0.0 ? -a : a;
}

void computeCurvatureFunction(const ScanPoints& points, const ScanSegmentation& segmentation,
                              double length_tolerance, CurvatureFunction& out, const std::vector<std::uint8_t>* only) {
  if (!(length_tolerance > 0.0) || !std::isfinite(length_tolerance))
    throw std::invalid_argument("curvature length tolerance U = " + std::to_string(length_tolerance) +
                                " m must be > 0");
  const std::size_t n = points.size();
  out.maximum_length.assign(n, 0);
  out.value.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.gradient.assign(n, 0.0);
  out.arc_length.assign(n, 0.0);
  if (only && only->size() != n)
    throw std::invalid_argument("curvature function: " + std::to_string(only->size()) + " beam flags for " +
                                std::to_string(n) + " points");
  const auto wanted = [only](std::size_t i) { return !only || (*only)[i] != 0; };
  for (const Segment& s : segmentation.segments) {
    bool any = !only;
    for (std::size_t i = s.first; !any && i <= s.last; ++i) any = wanted(i);
    if (!any) continue;
    for (std::size_t i = s.first + 1; i <= s.last; ++i)
      out.arc_length[i] = out.arc_length[i - 1] + (points[i] - points[i - 1]).norm();
    if (s.first == s.last) continue;  // one point: no direction
    // Eq. (10): extend the chain end e while the path i..e stays shorter than its chord plus U. The end of
    // any earlier point's chain is a valid start for i's (triangle inequality), so beams can be skipped.
    std::size_t end = s.first + 1;
    for (std::size_t i = s.first; i < s.last; ++i) {
      if (!wanted(i) && !(i + 1 == s.last && wanted(s.last))) continue;
      if (end < i + 1) end = i + 1;
      while (end < s.last &&
             out.arc_length[end + 1] - out.arc_length[i] < (points[end + 1] - points[i]).norm() + length_tolerance)
        ++end;
      out.maximum_length[i] = static_cast<int>(end - i);
      const Eigen::Vector2d chord = points[end] - points[i];  // Eq. (11), its sums telescoped
      out.value[i] = directionAngle(chord);
    }
    out.maximum_length[s.last] = out.maximum_length[s.last - 1];
    out.value[s.last] = out.value[s.last - 1];  // g_N = g_{N-1}
    if (only) continue;
    for (std::size_t i = s.first; i < s.last; ++i) out.gradient[i] = wrapAngle(out.value[i + 1] - out.value[i]);  // Eq. (12)
  }
}

CurvatureSample forwardCurvature(const ScanSegmentation& segmentation, const CurvatureFunction& curvature,
                                 std::size_t i) {
  CurvatureSample sample;
  sample.value = curvature.value[i];
  const int segment = segmentation.segment_index[i];
  const bool last = segment >= 0 && segmentation.segments[static_cast<std::size_t>(segment)].last == i && i > 0;
  const std::size_t from = last ? i - 1 : i;  // g_N = g_{N-1}: the chord of N-1
  sample.position = static_cast<double>(from) + 0.5 * curvature.maximum_length[from];
  return sample;
}

CurvatureSample backwardCurvature(const ScanPoints& points, const ScanSegmentation& segmentation,
                                  const CurvatureFunction& curvature, double length_tolerance, std::size_t i) {
  CurvatureSample sample;
  sample.position = static_cast<double>(i);
  const int segment = segmentation.segment_index[i];
  if (segment < 0 || segmentation.segments[static_cast<std::size_t>(segment)].first == i) return sample;
  const std::size_t first = segmentation.segments[static_cast<std::size_t>(segment)].first;
  const std::vector<double>& s = curvature.arc_length;
  std::size_t start = i - 1;
  while (start > first && s[i] - s[start - 1] < (points[i] - points[start - 1]).norm() + length_tolerance) --start;
  sample.value = directionAngle(points[i] - points[start]);
  sample.position = 0.5 * static_cast<double>(start + i);
  return sample;
}

}  // namespace polarscan
