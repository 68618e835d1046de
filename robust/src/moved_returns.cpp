#include <polarscan/robust/moved_returns.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include <polarscan/common/planar_pose.h>

namespace polarscan {

namespace {

void require(bool ok, const char* field, const char* range, double value) {
  if (!ok)
    throw std::invalid_argument(std::string("moved-return parameter ") + field + " = " + std::to_string(value) +
                                " is out of range (" + range + ")");
}

}  // namespace

void MovedReturnParameters::validate(double angle_increment) const {
  require(range_noise >= 0.0 && std::isfinite(range_noise), "range_noise", ">= 0 m", range_noise);
  require(confidence > 0.0 && std::isfinite(confidence), "confidence", "> 0", confidence);
  require(min_margin > 0.0 && std::isfinite(min_margin), "min_margin", "> 0 m", min_margin);
  require(neighbour_beams >= 1 && neighbour_beams <= 9, "neighbour_beams", "1 to 9", neighbour_beams);
  require(segment_share > 0.0 && segment_share <= 1.0, "segment_share", "(0, 1]", segment_share);
  require(min_run >= 1, "min_run", ">= 1", static_cast<double>(min_run));
  require(widen <= 5, "widen", "0 to 5", static_cast<double>(widen));
  require(min_resolved_beams >= 0.0 && std::isfinite(min_resolved_beams), "min_resolved_beams", ">= 0",
          min_resolved_beams);
  segmentation.validate(angle_increment);
}

MovedReturnDetector::MovedReturnDetector(const MovedReturnParameters& parameters) : parameters_(parameters) {}

const MovedReturns& MovedReturnDetector::detect(const PolarScan& scan, const PolarScan& other,
                                                const Eigen::Vector3d& other_pose, const Eigen::Matrix3d& covariance) {
  for (const PolarScan* s : {&scan, &other}) {
    s->geometry.validate();
    if (s->ranges.size() != s->geometry.beam_count)
      throw ScanModelError("PolarScan has " + std::to_string(s->ranges.size()) + " ranges for " +
                           std::to_string(s->geometry.beam_count) + " beams");
  }
  parameters_.validate(scan.geometry.angle_increment);
  if (!other_pose.allFinite() || !covariance.allFinite())
    throw std::invalid_argument("moved-return detection: the pose or its covariance is not finite");
  result_ = MovedReturns();
  segmentation_.segments.clear();  // made by decidePerSegment where a return moved
  segmentation_.breakpoint.clear();
  segmentation_.segment_index.clear();
  classifyReturns(scan, other, other_pose, covariance);
  decidePerSegment(scan, other);
  return result_;
}

void MovedReturnDetector::classifyReturns(const PolarScan& scan, const PolarScan& other,
                                          const Eigen::Vector3d& other_pose, const Eigen::Matrix3d& covariance) {
  const std::size_t n = scan.ranges.size();
  // Eqs. (1)-(2) with the pose of this scan's sensor in the other's frame.
  projected_input_.geometry = scan.geometry;
  projected_input_.range = scan.ranges;
  beams_.build(scan.geometry);
  projectScan(projected_input_, beams_, inversePlanarPose(other_pose), other.geometry, projected_);

  const double sigma_xy = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance.topLeftCorner<2, 2>(),
                                                                         Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .maxCoeff();
  const double sigma_theta = std::max(0.0, covariance(2, 2));
  const double noise = 2.0 * parameters_.range_noise * parameters_.range_noise + std::max(0.0, sigma_xy);
  const long m = static_cast<long>(other.ranges.size());
  const long k = parameters_.neighbour_beams;
  const double half_window = 0.5 * static_cast<double>(k - 1);
  const double k2 = parameters_.confidence * parameters_.confidence;
  const double min_margin2 = parameters_.min_margin * parameters_.min_margin;
  result_.evidence.assign(n, ReturnEvidence::kNoReturn);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(scan.ranges[i])) continue;
    ReturnEvidence& evidence = result_.evidence[i];
    evidence = ReturnEvidence::kUnseen;
    const double rho = projected_.range[i];
    const double start = std::floor(projected_.index[i] - half_window + 0.5);  // the k nearest beams
    if (!(start >= 0.0 && start + static_cast<double>(k) <= static_cast<double>(m)) || !std::isfinite(rho)) continue;
    const double margin2 = k2 * (noise + rho * rho * sigma_theta);
    const double margin = margin2 > min_margin2 ? std::sqrt(margin2) : parameters_.min_margin;
    bool all_beyond = true, any_near = false;
    for (long j = static_cast<long>(start); j < static_cast<long>(start) + k && (all_beyond || !any_near); ++j) {
      const double r = other.ranges[static_cast<std::size_t>(j)];  // NaN: no return, no evidence
      all_beyond = all_beyond && r > rho + margin;
      any_near = any_near || std::abs(r - rho) <= margin;
    }  // a near neighbour settles both: the return is not moved, and it is static
    if (all_beyond) {
      evidence = ReturnEvidence::kMoved;
      ++result_.moved_count;
    } else if (any_near) {
      evidence = ReturnEvidence::kStatic;
    }
  }
}

void MovedReturnDetector::decidePerSegment(const PolarScan& scan, const PolarScan& other) {
  if (result_.moved_count == 0) return;
  if (directions_.size() != scan.geometry.beam_count || directions_geometry_ != scan.geometry) {
    bearingDirections(scan.geometry, directions_);
    directions_geometry_ = scan.geometry;
  }
  toScanPoints(scan, directions_, points_);
  segmentScan(scan, points_, parameters_.segmentation, segmentation_);
  std::vector<ReturnEvidence>& ev = result_.evidence;
  const double min_beams = parameters_.min_resolved_beams * other.geometry.angle_increment / scan.geometry.angle_increment;
  for (const Segment& s : segmentation_.segments) {
    if (static_cast<double>(s.size()) < min_beams) {  // may lie between the other scan's rays
      for (std::size_t i = s.first; i <= s.last; ++i)
        if (ev[i] == ReturnEvidence::kMoved) {
          ev[i] = ReturnEvidence::kUnseen;
          --result_.moved_count;
        }
      continue;
    }
    std::size_t moved = 0, tested = 0;
    for (std::size_t i = s.first; i <= s.last; ++i) {
      moved += ev[i] == ReturnEvidence::kMoved;
      tested += ev[i] == ReturnEvidence::kMoved || ev[i] == ReturnEvidence::kStatic;
    }
    if (moved == 0) continue;
    if (static_cast<double>(moved) >= parameters_.segment_share * static_cast<double>(tested)) {
      addTarget(s.first, s.last);
      continue;
    }
    // Runs of moved returns, interrupted by unseen ones and ended by static ones.
    std::size_t i = s.first;
    while (i <= s.last) {
      if (ev[i] != ReturnEvidence::kMoved) {
        ++i;
        continue;
      }
      std::size_t last = i, count = 1;
      for (std::size_t j = i + 1; j <= s.last && ev[j] != ReturnEvidence::kStatic; ++j)
        if (ev[j] == ReturnEvidence::kMoved) {
          last = j;
          ++count;
        }
      if (count >= parameters_.min_run)
        addTarget(i - std::min(parameters_.widen, i - s.first), last + std::min(parameters_.widen, s.last - last));
      i = last + 1;
    }
  }
}

void MovedReturnDetector::addTarget(std::size_t first, std::size_t last) {
  std::vector<RestorationTarget>& targets = result_.targets;
  if (!targets.empty() && first <= targets.back().last + 1) {  // touching the previous one (widened runs)
    result_.target_beam_count -= targets.back().last - targets.back().first + 1;
    targets.back().last = std::max(targets.back().last, last);
    result_.target_beam_count += targets.back().last - targets.back().first + 1;
    return;
  }
  targets.push_back({first, last, TargetReason::kMoved});
  result_.target_beam_count += last - first + 1;
}

}  // namespace polarscan
