#include <polarscan/filters/segmentation.h>

#include <stdexcept>

namespace polarscan {

SegmentationMethod parseSegmentationMethod(const std::string& name) {
  if (name == "abd" || name == "adaptive") return SegmentationMethod::kAdaptiveBreakpoint;
  if (name == "distance") return SegmentationMethod::kDistance;
  throw std::invalid_argument("unknown segmentation '" + name + "' (expected abd or distance)");
}

const char* toString(SegmentationMethod method) {
  return method == SegmentationMethod::kAdaptiveBreakpoint ? "abd" : "distance";
}

void SegmentationParameters::validate(double angle_increment) const {
  if (!(lambda > angle_increment && lambda <= M_PI / 2.0))
    throw std::invalid_argument("segmentation lambda = " + std::to_string(lambda) +
                                " rad must lie in (angle increment, pi/2]");
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument("segmentation sigma = " + std::to_string(sigma) + " m must be >= 0");
  if (!(distance > 0.0) || !std::isfinite(distance))
    throw std::invalid_argument("segmentation distance = " + std::to_string(distance) + " m must be > 0");
}

double adaptiveBreakpointThreshold(double previous_range, double increment, double lambda, double sigma) {
  return previous_range * std::sin(increment) / std::sin(lambda - increment) + sigma;  // Eq. (9)
}

void segmentScan(const PolarScan& scan, const ScanPoints& points, const SegmentationParameters& parameters,
                 ScanSegmentation& out) {
  const std::size_t n = points.size();
  out.segments.clear();
  out.breakpoint.assign(n, 0);
  out.segment_index.assign(n, -1);
  const bool abd = parameters.method == SegmentationMethod::kAdaptiveBreakpoint;
  const double increment = scan.geometry.angle_increment;
  // Eq. (9) is linear in r_{i-1}: D_max = r_{i-1} * factor + sigma.
  const double factor = adaptiveBreakpointThreshold(1.0, increment, parameters.lambda, 0.0);
  // With no return at i-1, separated() is never asked: a segment starts at i anyway.
  auto separated = [&](std::size_t i) {
    const double gap_sq = (points[i] - points[i - 1]).squaredNorm();
    if (abd) {
      const double d_max = scan.ranges[i - 1] * factor + parameters.sigma;
      return gap_sq > d_max * d_max;
    }
    return gap_sq >= parameters.distance * parameters.distance;  // Eq. (5)
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!isReturn(points[i])) continue;
    const bool starts = out.segments.empty() || out.segments.back().last + 1 != i || separated(i);
    if (starts)
      out.segments.push_back(Segment{i, i});
    else
      out.segments.back().last = i;
    out.segment_index[i] = static_cast<int>(out.segments.size() - 1);
  }
  // Every segment end that is not the first or last beam borders a discontinuity or a beam without return.
  for (const Segment& s : out.segments) {
    if (s.first > 0) out.breakpoint[s.first] = 1;
    if (s.last + 1 < n) out.breakpoint[s.last] = 1;
  }
}

}  // namespace polarscan
