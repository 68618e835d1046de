#include <polarscan/filters/restoration_targets.h>

#include <stdexcept>

namespace polarscan {

const char* toString(TargetReason reason) {
  switch (reason) {
    case TargetReason::kSegmentSize: return "size";
    case TargetReason::kCurvatureGradient: return "gradient";
    case TargetReason::kMoved: return "moved";
  }
  return "?";
}

void TargetParameters::validate() const {
  if (!(c1 >= 0.0 && c1 <= c2))
    throw std::invalid_argument("restoration c1 = " + std::to_string(c1) + " must lie in [0, c2]");
  if (!(c2 <= 1.0)) throw std::invalid_argument("restoration c2 = " + std::to_string(c2) + " must lie in [c1, 1]");
  if (!(gradient_threshold > 0.0 && gradient_threshold <= M_PI))
    throw std::invalid_argument("restoration gradient threshold p = " + std::to_string(gradient_threshold) +
                                " rad must lie in (0, pi]");
}

namespace {

/** Table 3, lines 5-13, inside one segment (corrected flag logic and size bound, see the header). */
void findGradientRuns(const Segment& s, const std::vector<double>& gradient, double p, double max_points,
                      std::vector<RestorationTarget>& targets) {
  const auto peak = [&](std::size_t j) { return std::abs(gradient[j]) >= p; };  // Eq. (14)
  bool open = false;  // the flag X
  std::size_t a = 0;
  std::size_t j = s.first;
  while (j < s.last) {  // theta at s.last is not defined inside the segment
    if (!peak(j)) {
      ++j;
      continue;
    }
    std::size_t cluster_end = j;  // consecutive peaks are one turn
    while (cluster_end + 1 < s.last && peak(cluster_end + 1)) ++cluster_end;
    if (open && static_cast<double>(cluster_end - a) <= max_points) {  // a+1..cluster_end, at most c2 N points
      targets.push_back(RestorationTarget{a + 1, cluster_end, TargetReason::kCurvatureGradient});
      open = false;
    } else {  // the first turn leaves the static surface after point j; a run too wide for an obstacle
      a = j;  // is static structure between two corners, and its closing turn may open the next run
      open = true;
    }
    j = cluster_end + 1;
  }
}

}  // namespace

void findRestorationTargets(const ScanSegmentation& segmentation, const CurvatureFunction& curvature,
                            std::size_t beam_count, const TargetParameters& parameters,
                            std::vector<RestorationTarget>& targets) {
  targets.clear();
  const double n = static_cast<double>(beam_count);
  for (const Segment& s : segmentation.segments) {
    const double l = static_cast<double>(s.size());
    if (parameters.c1 * n <= l && l <= parameters.c2 * n)  // Eq. (13)
      targets.push_back(RestorationTarget{s.first, s.last, TargetReason::kSegmentSize});
    else
      findGradientRuns(s, curvature.gradient, parameters.gradient_threshold, parameters.c2 * n, targets);
  }
}

}  // namespace polarscan
