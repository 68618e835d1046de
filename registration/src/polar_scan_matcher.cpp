#include <polarscan/registration/polar_scan_matcher.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <polarscan/common/angle.h>

namespace polarscan {

namespace {

/** Parabolic refinement needs a curvature above this [m] (the reference's 0.01 cm). */
constexpr double kMinOrientationCurvature = 1e-4;
/** Two-sided 99 % quantile of the standard normal: agreementContrast() orders two poses beyond it. */
constexpr double kContrastZ = 2.576;

/** Copies `range` into the masked form, usable(j) deciding the mask. */
template <typename Usable>
void fillMasked(const std::vector<float>& range, Usable usable, MaskedRanges& out) {
  const std::size_t n = range.size();
  out.range.resize(n);
  out.mask.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const bool ok = usable(j);
    out.range[j] = ok ? range[j] : 0.0f;
    out.mask[j] = ok ? 1.0f : 0.0f;
  }
}

}  // namespace

void PolarScanMatcher::setConfig(const PsmConfig& config) {
  validatePsmConfig(config);
  const PsmPreprocessingConfig& a = config.preprocessing;
  const PsmPreprocessingConfig& b = config_.preprocessing;
  if (a.median_window != b.median_window || a.range_min != b.range_min || a.range_max != b.range_max ||
      a.segment_max_distance != b.segment_max_distance || config.matching.normal_span != config_.matching.normal_span)
    reference_ready_ = false;
  config_ = config;
}

void PolarScanMatcher::setReference(const PolarScan& reference) {
  reference_raw_ = reference;
  has_reference_ = true;
  reference_ready_ = false;
}

const PreprocessedScan& PolarScanMatcher::getReference() {
  prepareReference();
  return reference_;
}

void PolarScanMatcher::prepareReference() {
  if (reference_ready_ || !has_reference_) return;
  preprocessScan(reference_raw_, config_.preprocessing, reference_);
  reference_beams_.build(reference_.geometry);
  fillMasked(reference_.range, [this](std::size_t j) { return reference_.valid[j] != 0; }, reference_masked_);
  computeRangeSlopes(reference_, reference_masked_);
  estimateSurfaceNormals(reference_, reference_beams_, config_.matching.normal_span, reference_normals_);
  translation_rows_.build(reference_, reference_beams_, &reference_normals_);
  reference_ready_ = true;
  ++reference_preprocess_count_;
}

ResidualSelection PolarScanMatcher::selection() const {
  ResidualSelection s;
  s.range_min = config_.preprocessing.range_min;
  s.range_max = config_.preprocessing.range_max;
  s.max_error = config_.matching.max_error;
  s.weighting_factor = config_.matching.weighting_factor;
  return s;
}

ResidualSelection PolarScanMatcher::robustSelection(const ResidualSelection& select) {
  const PsmMatchingConfig& m = config_.matching;
  if (m.robust_scale_factor <= 0.0) return select;
  // Medians up to the largest float x with k (1.4826 x) <= floor give C = floor^2: no selection needed.
  float at_most = static_cast<float>(m.robust_scale_floor / (1.4826 * m.robust_scale_factor));
  while (m.robust_scale_factor * (1.4826 * static_cast<double>(at_most)) > m.robust_scale_floor)
    at_most = std::nextafter(at_most, 0.0f);
  while (m.robust_scale_factor * (1.4826 * static_cast<double>(std::nextafter(at_most, 1.0f))) <= m.robust_scale_floor)
    at_most = std::nextafter(at_most, 1.0f);
  const double scale = robustResidualScale(translation_rows_, resampled_, select, residual_scratch_, at_most);
  if (!std::isfinite(scale)) return select;
  const double s = std::max(m.robust_scale_floor, m.robust_scale_factor * scale);
  ResidualSelection robust = select;
  robust.weighting_factor = std::min(select.weighting_factor, s * s);
  return robust;
}

void PolarScanMatcher::projectAndResample(const Eigen::Vector3d& pose) {
  if (resampled_valid_ && pose == resampled_pose_) return;  // e.g. after an orientation step of 0 beams
  resampled_pose_ = pose;
  resampled_valid_ = true;
  projectScan(current_, current_beams_, pose, reference_.geometry, projected_);
  resampleScan(current_, projected_, reference_.geometry, resampled_);
}

PsmResult PolarScanMatcher::match(const PolarScan& current, const Eigen::Vector3d& guess,
                                  const IterationCallback& callback) {
  PsmResult result;
  result.pose = guess.allFinite() ? guess : Eigen::Vector3d::Zero();
  const auto fail = [&result](PsmFailure reason, const std::string& message) {
    result.converged = false;
    result.failure = reason;
    result.message = message;
    return result;
  };
  if (!guess.allFinite()) return fail(PsmFailure::kInvalidInput, "the initial guess is not finite");
  if (!has_reference_) return fail(PsmFailure::kInvalidInput, "no reference scan was set");
  if (!current.geometry.isValid() || current.ranges.size() != current.geometry.beam_count)
    return fail(PsmFailure::kInvalidInput, "the current scan's geometry does not match its ranges");
  prepareReference();
  const PsmMatchingConfig& m = config_.matching;
  const std::size_t min_valid = m.min_valid_points;
  const auto tooFew = [&](const char* which, std::size_t count) {
    std::ostringstream os;
    os << "the " << which << " scan has " << count << " valid readings in (" << config_.preprocessing.range_min
       << ", " << config_.preprocessing.range_max << ") m, at least " << min_valid << " (min_valid_points) are needed";
    return fail(PsmFailure::kTooFewValidBearings, os.str());
  };
  if (reference_.valid_count < min_valid) return tooFew("reference", reference_.valid_count);
  preprocessScan(current, config_.preprocessing, current_);
  if (current_.valid_count < min_valid) return tooFew("current", current_.valid_count);
  current_beams_.build(current_.geometry);
  resampled_valid_ = false;

  Run run = iterate(result.pose, true, callback);
  if (run.failure == PsmFailure::kNone && run.has_rival) settleOrientation(run, result.pose);
  MatchQuality quality = evaluate(run);
  if (run.failure == PsmFailure::kNone && quality.translation_condition < m.restart_condition)
    restartAlongWeakDirection(run, quality);
  result.pose = run.pose;
  result.iterations = run.iterations;
  result.failure = run.failure;
  result.message = run.message;
  result.mean_residual = quality.mean_residual;
  result.used_bearings = quality.used;
  result.covariance = quality.covariance;
  if (result.failure != PsmFailure::kNone) return result;
  if (quality.translation_condition < m.singular_ratio) {
    std::ostringstream os;
    os << "the translation is not observable: the surfaces constrain one direction " << quality.translation_condition
       << " times as much as the other (< singular_ratio " << m.singular_ratio << "), e.g. a featureless corridor";
    return fail(PsmFailure::kSingularTranslation, os.str());
  }
  const double moved = (result.pose.head<2>() - guess.head<2>()).norm();
  const double turned = std::abs(wrapAngle(result.pose.z() - guess.z()));
  if (moved > m.max_motion_translation || turned > m.max_motion_rotation) {
    std::ostringstream os;
    os << "the match moved " << moved << " m and " << turned << " rad from the guess, beyond the motion bound ("
       << m.max_motion_translation << " m, " << m.max_motion_rotation << " rad)";
    return fail(PsmFailure::kOutsideMotionBound, os.str());
  }
  if (!run.stopped && m.failure_after_max_iterations) {
    std::ostringstream os;
    os << "the stop rule did not hold within " << m.max_iterations << " iterations";
    return fail(PsmFailure::kMaxIterations, os.str());
  }
  result.converged = true;
  return result;
}

std::size_t PolarScanMatcher::correlationLags() const {
  // At least the median filter's window less one, plus one for the resampling between beams.
  // No more lags than beams (a grid of tiny increments would not fit a size_t).
  const double span = std::min(config_.matching.residual_correlation_span / reference_.geometry.angle_increment,
                               static_cast<double>(reference_.geometry.beam_count));
  return static_cast<std::size_t>(std::max(static_cast<double>(config_.preprocessing.median_window), std::round(span)));
}

MatchQuality PolarScanMatcher::evaluate(const Run& run) {
  projectAndResample(run.pose);
  return evaluateMatch(translation_rows_, resampled_, run.pose, run.selection, config_.matching.residual_sigma_floor,
                       correlationLags());
}

void PolarScanMatcher::agreementTerms(const Eigen::Vector3d& pose, std::vector<double>& terms) {
  projectAndResample(pose);
  const ResidualBounds bounds(selection());
  const double c = config_.matching.robust_scale_floor * config_.matching.robust_scale_floor;
  terms.resize(resampled_.range.size());
  for (std::size_t j = 0; j < resampled_.range.size(); ++j) {
    const float dr = translation_rows_.range[j] - resampled_.range[j];
    const bool use = bounds.usable(translation_rows_.valid[j], resampled_.flags[j], resampled_.range[j], dr);
    terms[j] = use ? c / (static_cast<double>(dr) * dr + c) : 0.0;
  }
}

double PolarScanMatcher::agreement(const Eigen::Vector3d& pose) {
  agreementTerms(pose, terms_a_);
  double sum = 0.0;
  for (const double t : terms_a_) sum += t;
  return sum;
}

double PolarScanMatcher::agreementContrast(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tau) {
  agreementTerms(a, terms_a_);
  agreementTerms(b, terms_b_);
  const std::size_t n = terms_a_.size();
  double sum = 0.0, square_sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    terms_a_[j] -= terms_b_[j];
    sum += terms_a_[j];
    square_sum += terms_a_[j] * terms_a_[j];
  }
  if (!(square_sum > 0.0)) return 0.0;
  return sum / std::sqrt(tau * square_sum);
}

void PolarScanMatcher::settleOrientation(Run& run, const Eigen::Vector3d& guess) {
  Eigen::Vector3d start = guess;
  start.z() = run.rival_rotation;
  Run rival = iterate(start, false, IterationCallback());
  run.iterations += rival.iterations;
  rival.iterations = run.iterations;
  if (rival.failure != PsmFailure::kNone) return;  // the rival does not hold up
  const PsmMatchingConfig& m = config_.matching;
  if ((rival.pose.head<2>() - guess.head<2>()).norm() > m.max_motion_translation ||
      std::abs(wrapAngle(rival.pose.z() - guess.z())) > m.max_motion_rotation)
    return;  // the motion bound settles it
  const MatchQuality quality = evaluate(run);
  Eigen::Vector3d apart = rival.pose - run.pose;
  apart.z() = wrapAngle(apart.z());
  const Eigen::LLT<Eigen::Matrix3d> llt(quality.covariance);
  if (llt.info() == Eigen::Success && apart.dot(llt.solve(apart)) < kChiSquare3Dof99) return;  // the same pose
  const double z = agreementContrast(run.pose, rival.pose, quality.correlation_time);
  if (z > kContrastZ) return;
  if (z < -kContrastZ) {
    run = rival;
    return;
  }
  std::ostringstream os;
  os << "ambiguous orientation: the orientation search's best rotation has a rival at " << run.rival_rotation * 180.0 / M_PI
     << " deg (mean range difference " << run.rival_gap << " m above the best's, within the margin " << run.rival_margin
     << " m); the two converge to (" << run.pose.x() << " m, " << run.pose.y() << " m, " << run.pose.z() * 180.0 / M_PI
     << " deg) and (" << rival.pose.x() << " m, " << rival.pose.y() << " m, " << rival.pose.z() * 180.0 / M_PI
     << " deg), which the bearings cannot tell apart (paired agreement z = " << z << ", |z| < " << kContrastZ
     << "); a motion bound (max_motion_rotation) or a closer guess settles it";
  run.failure = PsmFailure::kAmbiguousOrientation;
  run.message = os.str();
}

void PolarScanMatcher::restartAlongWeakDirection(Run& run, MatchQuality& quality) {
  const PsmMatchingConfig& m = config_.matching;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(quality.covariance.topLeftCorner<2, 2>());
  const Eigen::Vector2d weak = eigen.eigenvectors().col(1);  // the largest variance
  double best_score = agreement(run.pose);
  int iterations = run.iterations;
  std::vector<Eigen::Vector3d> ends{run.pose};
  for (const double side : {1.0, -1.0}) {
    Eigen::Vector3d start = run.pose;
    start.head<2>() += side * m.restart_distance * weak;
    const Eigen::Vector3d origin = run.pose;
    Run candidate = iterate(start, false, IterationCallback(), &origin);
    iterations += candidate.iterations;
    if (candidate.failure != PsmFailure::kNone || candidate.returned) continue;
    ends.push_back(candidate.pose);
    const double score = agreement(candidate.pose);
    if (score > best_score) {
      best_score = score;
      run = candidate;
    }
  }
  run.iterations = iterations;
  quality = evaluate(run);
  coverRivalEnds(run.pose, ends, quality);
}

void PolarScanMatcher::coverRivalEnds(const Eigen::Vector3d& pose, const std::vector<Eigen::Vector3d>& ends,
                                      MatchQuality& quality) {
  const Eigen::Matrix3d covariance = quality.covariance;
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  if (llt.info() != Eigen::Success) return;
  for (const Eigen::Vector3d& end : ends) {
    Eigen::Vector3d apart = end - pose;
    apart.z() = wrapAngle(apart.z());
    if (apart.dot(llt.solve(apart)) < kChiSquare3Dof99) continue;  // the same minimum
    if (agreementContrast(pose, end, quality.correlation_time) > kContrastZ) continue;  // clearly worse
    quality.covariance += apart * apart.transpose();
  }
}

PolarScanMatcher::Run PolarScanMatcher::iterate(const Eigen::Vector3d& start, bool search_orientation,
                                                const IterationCallback& callback, const Eigen::Vector3d* basin) {
  const PsmMatchingConfig& m = config_.matching;
  const std::size_t min_valid = m.min_valid_points;
  const double increment = reference_.geometry.angle_increment;
  const ResidualSelection select = selection();
  OrientationSearchOptions orientation_options;
  orientation_options.min_common = min_valid;
  orientation_options.refinement = m.translation_jacobian == PsmTranslationJacobian::kSurfaceNormal
                                       ? PsmOrientationRefinement::kNone
                                       : m.orientation_refinement;
  orientation_options.min_curvature = kMinOrientationCurvature;
  orientation_options.max_error = m.max_error;
  orientation_options.weighting_factor = m.weighting_factor;
  // A motion bound keeps the first search, and so its peaks and their rivals, within what the robot can turn.
  // In double before the cast: a bound of many beams (a tiny increment) would not fit an int.
  const double bound_beams = std::floor(m.max_motion_rotation / increment);
  const int first_window =
      bound_beams < m.orientation_window ? std::max(1, static_cast<int>(bound_beams)) : m.orientation_window;
  Run run;
  run.selection = select;
  const auto fail = [&run](PsmFailure reason, const std::string& message) {
    run.failure = reason;
    run.message = message;
  };
  ResidualSelection& step_select = run.selection;

  Eigen::Vector3d pose = start;
  double last_translation = 0.0, last_rotation = 0.0;
  int small_in_a_row = 0;
  bool first_orientation = search_orientation;
  // With kSurfaceNormal rows the translation step carries the rotation, so the whole-beam search may run
  // only once (first); the reference alternates throughout.
  const bool alternate = m.repeat_orientation_search || m.translation_jacobian != PsmTranslationJacobian::kSurfaceNormal;
  for (int iter = 0; iter < m.max_iterations && run.failure == PsmFailure::kNone; ++iter) {
    projectAndResample(pose);
    if (iter % 2 == 0 && (alternate ? search_orientation || iter > 0 : first_orientation)) {
      fillMasked(resampled_.range, [this](std::size_t j) { return resampled_.flags[j] == 0; }, current_masked_);
      OrientationSearchOptions search = orientation_options;
      search.window = first_orientation ? first_window : std::min(first_window, m.orientation_refine_window);
      OrientationStep step = searchOrientation(reference_masked_, current_masked_, search, orientation_scratch_);
      if (step.found && step.at_edge && search.window < first_window) {
        search.window = first_window;
        step = searchOrientation(reference_masked_, current_masked_, search, orientation_scratch_);
      }
      if (first_orientation && step.has_rival) {
        run.has_rival = true;
        run.rival_rotation = pose.z() + step.rival_shift * increment;
        run.rival_gap = step.rival_gap;
        run.rival_margin = step.rival_margin;
      }
      first_orientation = false;
      if (!step.found) {
        std::ostringstream os;
        os << "orientation search: no rotation within +-" << m.orientation_window << " beams leaves " << min_valid
           << " (min_valid_points) bearings seen by both scans";
        fail(PsmFailure::kNoOrientationOverlap, os.str());
        break;
      }
      const double rotation = step.shift * increment;
      pose.z() += rotation;
      last_rotation = std::abs(rotation);
    } else {
      step_select = robustSelection(select);
      const TranslationStep step =
          estimateTranslation(translation_rows_, resampled_, step_select,
                              m.translation_jacobian == PsmTranslationJacobian::kSurfaceNormal, pose.head<2>(),
                              m.singular_ratio);
      // The messages are built only on failure: constructing a stream costs as much as a translation step.
      const auto failure = [&](PsmFailure reason, const auto& write) {
        std::ostringstream os;
        write(os);
        fail(reason, os.str());
      };
      if (step.common < min_valid) {
        failure(PsmFailure::kTooFewValidBearings, [&](std::ostream& os) {
          os << "translation step: only " << step.common << " bearings are seen by both scans, at least " << min_valid
             << " (min_valid_points) are needed";
        });
        break;
      }
      if (step.used < min_valid) {
        failure(PsmFailure::kDiverged, [&](std::ostream& os) {
          os << "diverged: only " << step.used << " of " << step.common << " common bearings agree within max_error "
             << m.max_error << " m, at least " << min_valid << " are needed";
        });
        break;
      }
      if (!(step.condition > 0.0)) {
        fail(PsmFailure::kSingularTranslation, "translation step: singular system (no bearing constrains one direction)");
        break;
      }
      if (!step.correction.allFinite() || step.correction.norm() > m.max_error) {
        failure(PsmFailure::kDiverged, [&](std::ostream& os) {
          os << "diverged: translation step of " << step.correction.norm() << " m exceeds max_error " << m.max_error << " m";
        });
        break;
      }
      pose.head<2>() += step.correction;
      pose.z() += step.rotation;
      last_translation = step.correction.cwiseAbs().sum();
      if (step.rotation != 0.0) last_rotation = std::abs(step.rotation);
    }
    run.iterations = iter + 1;
    if (callback) callback(pose);
    if (basin && (pose.head<2>() - basin->head<2>()).cwiseAbs().sum() < m.stop_translation &&
        std::abs(wrapAngle(pose.z() - basin->z())) < m.stop_rotation) {
      run.returned = true;
      break;
    }
    small_in_a_row = (last_translation < m.stop_translation && last_rotation < m.stop_rotation) ? small_in_a_row + 1 : 0;
    if (small_in_a_row >= m.stop_count) {
      run.stopped = true;
      break;
    }
  }
  if (std::abs(pose.z()) > M_PI) pose.z() = wrapAngle(pose.z());
  run.pose = pose;
  return run;
}

}  // namespace polarscan
