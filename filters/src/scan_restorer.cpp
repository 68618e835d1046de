#include <polarscan/filters/scan_restorer.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <polarscan/filters/bearing_resampling.h>

namespace polarscan {

namespace {

/** Floor of the occlusion test's 3 sigma [m], for sigma = 0 (noise-free scans in float clouds). */
constexpr double kMinOcclusionTolerance = 0.001;

}  // namespace

void RestorationParameters::validate(double angle_increment) const {
  segmentation.validate(angle_increment);
  if (!(length_tolerance > 0.0) || !std::isfinite(length_tolerance))
    throw std::invalid_argument("restoration length tolerance U = " + std::to_string(length_tolerance) +
                                " m must be > 0");
  targets.validate();
  if (!(max_chain_closure > 0.0))
    throw std::invalid_argument("restoration max chain closure = " + std::to_string(max_chain_closure) +
                                " (fraction of d) must be > 0");
}

ScanRestorer::ScanRestorer(const RestorationParameters& parameters) : parameters_(parameters) {}

const ScanPoints& ScanRestorer::restore(const PolarScan& scan) {
  if (!prepare(scan)) return output_;
  computeCurvatureFunction(points_, diagnostics_.segmentation, parameters_.length_tolerance, diagnostics_.curvature);
  findRestorationTargets(diagnostics_.segmentation, diagnostics_.curvature, scan.geometry.beam_count,
                         parameters_.targets, diagnostics_.targets);
  restoreTargets(scan.geometry.beam_count);
  return output_;
}

const ScanPoints& ScanRestorer::restore(const PolarScan& scan, const std::vector<RestorationTarget>& targets) {
  return restoreGiven(scan, targets, nullptr);
}

const ScanPoints& ScanRestorer::restore(const PolarScan& scan, const std::vector<RestorationTarget>& targets,
                                        const ScanSegmentation& segmentation) {
  const std::size_t n = scan.ranges.size();
  if (segmentation.segment_index.size() != n || segmentation.breakpoint.size() != n)
    throw std::invalid_argument("restoration: the given segmentation has " +
                                std::to_string(segmentation.segment_index.size()) + " beams for a " +
                                std::to_string(n) + "-beam scan");
  const auto& segments = segmentation.segments;
  for (std::size_t k = 0; k < segments.size(); ++k)
    if (segments[k].first > segments[k].last || segments[k].last >= n ||
        (k > 0 && segments[k].first <= segments[k - 1].last))
      throw std::invalid_argument("restoration: segment " + std::to_string(k) + " of the given segmentation (beams " +
                                  std::to_string(segments[k].first) + "-" + std::to_string(segments[k].last) +
                                  ") is off the scan or not after the previous one");
  const int count = static_cast<int>(segments.size());
  const auto named = std::find_if(segmentation.segment_index.begin(), segmentation.segment_index.end(),
                                  [count](int s) { return s < -1 || s >= count; });
  if (named != segmentation.segment_index.end())
    throw std::invalid_argument("restoration: beam " + std::to_string(named - segmentation.segment_index.begin()) +
                                " of the given segmentation names segment " + std::to_string(*named) + " of " +
                                std::to_string(count));
  return restoreGiven(scan, targets, &segmentation);
}

const ScanPoints& ScanRestorer::restoreGiven(const PolarScan& scan, const std::vector<RestorationTarget>& targets,
                                             const ScanSegmentation* segmentation) {
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const RestorationTarget& t = targets[k];
    if (t.first > t.last || t.last >= scan.ranges.size() || (k > 0 && t.first <= targets[k - 1].last))
      throw std::invalid_argument("restoration target " + std::to_string(k) + " (beams " + std::to_string(t.first) +
                                  "-" + std::to_string(t.last) + ") is off the " + std::to_string(scan.ranges.size()) +
                                  "-beam scan or not after the previous target");
  }
  if (!prepare(scan, segmentation)) return output_;
  // The interpolations read the curvature function beside the targets only: g at the anchors first-1 and
  // last+1, the polynomial's also at its outer samples first-2 and last+2 (and the arc length of their
  // segments).
  const std::size_t n = scan.ranges.size();
  const std::size_t reach = parameters_.interpolation == Interpolation::kPolynomial ? 2 : 1;
  beam_needed_.assign(n, 0);
  for (const RestorationTarget& t : targets)
    for (std::size_t d = 1; d <= reach; ++d) {
      if (t.first >= d) beam_needed_[t.first - d] = 1;
      if (t.last + d < n) beam_needed_[t.last + d] = 1;
    }
  computeCurvatureFunction(points_, diagnostics_.segmentation, parameters_.length_tolerance, diagnostics_.curvature,
                           &beam_needed_);
  diagnostics_.targets = targets;
  restoreTargets(scan.geometry.beam_count);
  return output_;
}

bool ScanRestorer::prepare(const PolarScan& scan, const ScanSegmentation* segmentation) {
  scan.geometry.validate();
  if (scan.ranges.size() != scan.geometry.beam_count)
    throw ScanModelError("PolarScan has " + std::to_string(scan.ranges.size()) + " ranges for " +
                         std::to_string(scan.geometry.beam_count) + " beams");
  parameters_.validate(scan.geometry.angle_increment);
  diagnostics_.clear();
  const std::size_t n = scan.geometry.beam_count;
  if (directions_.size() != n || directions_geometry_ != scan.geometry) {
    bearingDirections(scan.geometry, directions_);
    directions_geometry_ = scan.geometry;
  }
  toScanPoints(scan, directions_, points_);
  output_ = points_;
  diagnostics_.restored.assign(n, 0);
  if (scan.validCount() < 3) {
    diagnostics_.note = "fewer than 3 returns: passed through unchanged";
    return false;
  }
  if (segmentation)
    diagnostics_.segmentation = *segmentation;
  else
    segmentScan(scan, points_, parameters_.segmentation, diagnostics_.segmentation);
  return true;
}

void ScanRestorer::restoreTargets(std::size_t beam_count) {
  markTargets(beam_count);
  restoreRuns();
}

void ScanRestorer::passThrough(const std::string& note) {
  diagnostics_.clear();
  diagnostics_.note = note;
}

void ScanRestorer::markTargets(std::size_t beam_count) {
  is_target_.assign(beam_count, 0);
  for (const RestorationTarget& t : diagnostics_.targets)
    for (std::size_t i = t.first; i <= t.last; ++i) is_target_[i] = 1;
  // Maximal runs of consecutive target beams: adjacent targets are restored together.
  for (std::size_t i = 0; i < beam_count; ++i) {
    if (!is_target_[i]) continue;
    RestorationRun run;
    run.first = i;
    while (i + 1 < beam_count && is_target_[i + 1]) ++i;
    run.last = i;
    run.outcome = anchorOutcome(run);
    diagnostics_.runs.push_back(run);
  }
}

RunOutcome ScanRestorer::anchorOutcome(const RestorationRun& run) const {
  if (run.first == 0 || !isReturn(points_[run.first - 1])) return RunOutcome::kNoLeftNeighbour;
  if (run.last + 1 == points_.size() || !isReturn(points_[run.last + 1])) return RunOutcome::kNoRightNeighbour;
  return RunOutcome::kRestored;
}

void ScanRestorer::restoreRuns() {
  split_runs_.clear();
  for (RestorationRun& run : diagnostics_.runs) {
    if (run.outcome == RunOutcome::kRestored) restoreAndFinish(run);
    if (run.outcome != RunOutcome::kNotOccluding || !splitIntoTargets(run)) split_runs_.push_back(run);
  }
  diagnostics_.runs.swap(split_runs_);
}

bool ScanRestorer::splitIntoTargets(const RestorationRun& run) {
  const auto inside = [&](const RestorationTarget& t) { return t.first >= run.first && t.last <= run.last; };
  if (std::count_if(diagnostics_.targets.begin(), diagnostics_.targets.end(), inside) < 2) return false;
  // Adjacent targets that fail the occlusion test together (a person beside a far wall piece that
  // Eq. 13 also took) are tried one by one, each anchored on its measured neighbours.
  for (const RestorationTarget& t : diagnostics_.targets) {
    if (!inside(t)) continue;
    RestorationRun sub;
    sub.first = t.first;
    sub.last = t.last;
    sub.outcome = anchorOutcome(sub);
    if (sub.outcome == RunOutcome::kRestored) restoreAndFinish(sub);
    split_runs_.push_back(sub);
  }
  return true;
}

void ScanRestorer::restoreAndFinish(RestorationRun& run) {
  const RunContext context{points_, diagnostics_.curvature, diagnostics_.segmentation, is_target_,
                           parameters_.length_tolerance, parameters_.max_chain_closure};
  run.restoration =
      restoreRun(context, run.first, run.last, parameters_.interpolation, scratch_, output_.data() + run.first);
  for (std::size_t i = run.first; i <= run.last; ++i) diagnostics_.restored[i] = 1;
  finishRun(run);
}

void ScanRestorer::finishRun(RestorationRun& run) {
  crossRestoredSurface(run);
  if (!passesInFrontOfMeasurements(run)) {
    resample(run);
    return;
  }
  if (run.restoration.used != Interpolation::kCartesian) {  // the chain bowed in front: try the chord
    run.restoration.used = Interpolation::kCartesian;
    for (std::size_t j = run.first; j <= run.last; ++j)
      output_[j] = cartesianLinear(points_[run.first - 1], points_[run.last + 1], j, run.first, run.last);
    crossRestoredSurface(run);
    if (!passesInFrontOfMeasurements(run)) {
      resample(run);
      return;
    }
  }
  run.outcome = RunOutcome::kNotOccluding;
  for (std::size_t j = run.first; j <= run.last; ++j) {
    output_[j] = points_[j];
    diagnostics_.restored[j] = 0;
  }
}

void ScanRestorer::crossRestoredSurface(const RestorationRun& run) {
  polyline_.assign(output_.begin() + static_cast<long>(run.first) - 1, output_.begin() + static_cast<long>(run.last) + 2);
  polyline_.front() = points_[run.first - 1];  // measured anchors (a split run's anchor may be restored)
  polyline_.back() = points_[run.last + 1];
  // When the vertices turn counter-clockwise one after the other as seen from the sensor (the usual
  // case), each beam crosses one edge, found by walking along with the beams; otherwise all edges.
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  bool monotonic = true;
  for (std::size_t k = 0; monotonic && k + 1 < polyline_.size(); ++k)
    monotonic = cross(polyline_[k], polyline_[k + 1]) > 0.0;
  const Eigen::Vector2d chord[2] = {polyline_.front(), polyline_.back()};
  std::size_t edge = 0;
  crossings_.resize(run.last + 1 - run.first);
  for (std::size_t i = run.first; i <= run.last; ++i) {
    const Eigen::Vector2d& u = directions_[i];
    double range = 0.0;
    bool hit = false;
    if (monotonic) {
      while (edge + 2 < polyline_.size() && cross(u, polyline_[edge + 1]) < 0.0) ++edge;
      hit = intersectRayWithPolyline(u, polyline_.data() + edge, 2, range);
    }
    if (!hit) hit = intersectRayWithPolyline(u, polyline_.data(), polyline_.size(), range) ||
                    intersectRayWithPolyline(u, chord, 2, range);
    crossings_[i - run.first] = hit ? range : std::numeric_limits<double>::quiet_NaN();
  }
}

bool ScanRestorer::passesInFrontOfMeasurements(const RestorationRun& run) const {
  const double tolerance = std::max(3.0 * parameters_.segmentation.sigma, kMinOcclusionTolerance);
  for (std::size_t i = run.first; i <= run.last; ++i)
    if (crossings_[i - run.first] < points_[i].norm() - tolerance) return true;  // NaN: no crossing, no evidence
  return false;
}

void ScanRestorer::resample(const RestorationRun& run) {
  if (!parameters_.resample_to_bearing_grid) return;
  for (std::size_t i = run.first; i <= run.last; ++i) {
    if (std::isfinite(crossings_[i - run.first])) {
      output_[i] = crossings_[i - run.first] * directions_[i];
    } else {  // the restored surface does not cross this bearing: keep the measurement
      output_[i] = points_[i];
      diagnostics_.restored[i] = 0;
    }
  }
}

}  // namespace polarscan
