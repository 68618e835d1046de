#include <polarscan/slam/keyframe_odometry.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <polarscan/slam/timestamps.h>

namespace polarscan {
namespace slam {

namespace {
void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("odometry ") + name + " = " + std::to_string(value) + " must be > 0");
}
void requireNonNegative(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("odometry ") + name + " = " + std::to_string(value) + " must be >= 0");
}

ScanMatcherConfig boundedMatcher(const OdometryConfig& config) {
  ScanMatcherConfig m = config.matcher;
  m.psm.matching.max_motion_translation = config.max_correction_translation;
  m.psm.matching.max_motion_rotation = config.max_correction_rotation;
  return m;
}
}  // namespace

void OdometryConfig::validate() const {
  requirePositive(keyframe_distance, "keyframe_distance");
  requirePositive(keyframe_angle, "keyframe_angle");
  requirePositive(max_correction_translation, "max_correction_translation");
  requirePositive(max_correction_rotation, "max_correction_rotation");
  requireNonNegative(min_sigma_translation, "min_sigma_translation");
  requireNonNegative(min_sigma_rotation, "min_sigma_rotation");
  requirePositive(odometry_sigma_translation, "odometry_sigma_translation");
  requirePositive(odometry_sigma_per_metre, "odometry_sigma_per_metre");
  requirePositive(odometry_sigma_rotation, "odometry_sigma_rotation");
  requirePositive(odometry_sigma_per_radian, "odometry_sigma_per_radian");
  requirePositive(odometry_gate, "odometry_gate");
  if (!(match_outlier_gate > 0.0))
    throw std::invalid_argument("odometry match_outlier_gate = " + std::to_string(match_outlier_gate) + " must be > 0");
  requirePositive(prior_sigma_per_metre, "prior_sigma_per_metre");
  requirePositive(prior_sigma_per_radian, "prior_sigma_per_radian");
  requirePositive(prior_disagreement_translation, "prior_disagreement_translation");
  requirePositive(prior_disagreement_rotation, "prior_disagreement_rotation");
  wide_basin.validate();
  noise_scale.validate();
  local_map.validate();
  refinement.validate();
  timing.validate();
}

KeyframeOdometry::KeyframeOdometry(const OdometryConfig& config)
    : config_((config.validate(), config)),
      matcher_(boundedMatcher(config)),
      local_map_(config.local_map),
      wide_basin_(config.wide_basin.matcher),
      timed_(config.use_timestamps),
      odometry_noise_(config.noise_scale),
      constant_velocity_noise_(config.noise_scale) {}

std::optional<Pose2> KeyframeOdometry::constantVelocityPrior(double timestamp) const {
  const std::size_t n = scans_.size();
  if (n < 2) return std::nullopt;
  // The last motion, scaled to this scan's time step (in scan order: one scan's motion per scan).
  const Pose2 last = scanPose(n - 1);
  const double dt_last = scans_[n - 1].timestamp - scans_[n - 2].timestamp;
  const double dt = timestamp - scans_[n - 1].timestamp;
  const double scale = timed_ ? std::min(dt / dt_last, 3.0) : 1.0;
  return compose(last, scale * between(scanPose(n - 2), last));
}

std::vector<Pose2> KeyframeOdometry::motionPriors(const ScanFrame& frame) const {
  const Pose2 last = scanPose(scans_.size() - 1);
  std::vector<Pose2> priors;
  if (frame.odometry && last_odometry_) priors.push_back(compose(last, between(*last_odometry_, *frame.odometry)));
  const std::optional<Pose2> constant = constantVelocityPrior(frame.timestamp);
  if (!constant) {
    if (priors.empty()) priors.push_back(last);
    return priors;
  }
  const auto disagree = [this](const Pose2& a, const Pose2& b) {
    const Pose2 d = between(a, b);
    return d.head<2>().norm() > config_.prior_disagreement_translation ||
           std::abs(d.z()) > config_.prior_disagreement_rotation;
  };
  if (priors.empty()) {
    // Without odometry, standing still is the other prediction: a robot that stops, or turns on the spot,
    // between two keyframes (the Radish orebro log has no odometry and keyframes 0.75 rad apart).
    priors.push_back(*constant);
    if (disagree(last, *constant)) priors.push_back(last);
    return priors;
  }
  if (disagree(priors.front(), *constant)) priors.push_back(*constant);
  return priors;
}

Eigen::Matrix3d KeyframeOdometry::edgeCovariance(const Eigen::Matrix3d& match) const {
  const double t = config_.min_sigma_translation, r = config_.min_sigma_rotation;
  return match + diagonalCovariance(t, r);
}

Eigen::Matrix3d KeyframeOdometry::modelCovariance(const Pose2& motion, bool odometry) const {
  const double d = motion.head<2>().norm(), turn = std::abs(motion.z());
  double t, r;
  if (odometry) {
    t = config_.odometry_sigma_translation + config_.odometry_sigma_per_metre * d;
    r = config_.odometry_sigma_rotation + config_.odometry_sigma_per_radian * turn;
  } else {
    t = config_.prior_sigma_per_metre * d + config_.prior_sigma_per_radian * turn;
    r = config_.prior_sigma_per_radian * turn + 0.1 * config_.prior_sigma_per_metre * d;
  }
  return edgeCovariance(diagonalCovariance(t, r));
}

Eigen::Matrix3d KeyframeOdometry::priorCovariance(const Pose2& motion, bool odometry) const {
  return (odometry ? odometry_noise_ : constant_velocity_noise_).scaled(modelCovariance(motion, odometry));
}

void KeyframeOdometry::measurePriors(const ScanMatch& m, const std::optional<Pose2>& odometry_motion,
                                     double timestamp) {
  // The match's own covariance, without the floors: they are there for PSM's overconfidence, and taking them
  // out of a precise prior's error would leave nothing of it.
  const Eigen::Matrix3d& match = m.covariance;
  const auto error = [&m](const Pose2& motion) {
    Eigen::Vector3d e = motion - m.pose;
    e.z() = wrapAngle(e.z());
    return e;
  };
  if (odometry_motion) odometry_noise_.add(error(*odometry_motion), modelCovariance(*odometry_motion, true), match);
  const std::optional<Pose2> constant = constantVelocityPrior(timestamp);
  if (!constant) return;
  const Pose2 last = scanPose(scans_.size() - 1);
  constant_velocity_noise_.add(error(between(keyframes_.back().pose, *constant)),
                               modelCovariance(between(last, *constant), false), match);
}

double KeyframeOdometry::distance(const ScanMatch& m, const Pose2& motion, const Eigen::Matrix3d& covariance) const {
  Pose2 o = motion;
  o.z() = m.pose.z() + wrapAngle(o.z() - m.pose.z());  // unwrapped next to the match's angle
  const Eigen::Vector3d e = o - m.pose;
  const double d = e.dot((edgeCovariance(m.covariance) + covariance).ldlt().solve(e));
  return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
}

double KeyframeOdometry::translationDistance(const ScanMatch& m, const Pose2& motion, const Eigen::Matrix3d& covariance) const {
  const Eigen::Vector2d e = motion.head<2>() - m.pose.head<2>();
  const Eigen::Matrix2d c = (edgeCovariance(m.covariance) + covariance).topLeftCorner<2, 2>();
  const double d = e.dot(c.ldlt().solve(e));
  return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
}

bool KeyframeOdometry::outvotedByPriors(const ScanMatch& m, const Pose2& odometry_motion, double timestamp) const {
  // The models as configured, not scaled: the scale is a median, and the errors that matter here are the
  // rare large ones (a wheel odometry that stalls in a turn), which a scale under 1 would let outvote the match.
  const std::optional<Pose2> constant = constantVelocityPrior(timestamp);
  if (!constant || !(translationDistance(m, odometry_motion, modelCovariance(odometry_motion, true)) > config_.match_outlier_gate))
    return false;
  const Pose2 last = scanPose(scans_.size() - 1);
  return translationDistance(m, between(keyframes_.back().pose, *constant), modelCovariance(between(last, *constant), false)) >
         config_.match_outlier_gate;
}

bool KeyframeOdometry::fuse(ScanMatch& m, const Pose2& odometry_motion) const {
  Pose2 o = odometry_motion;
  o.z() = m.pose.z() + wrapAngle(o.z() - m.pose.z());  // unwrapped next to the match's angle
  const Eigen::Matrix3d cm = edgeCovariance(m.covariance), co = priorCovariance(odometry_motion, true);
  if (!(distance(m, odometry_motion, co) <= config_.odometry_gate)) return false;
  const Eigen::Matrix3d im = cm.inverse(), io = co.inverse();
  const Eigen::Matrix3d fused = (im + io).inverse();
  m.pose = fused * (im * m.pose + io * o);
  m.pose.z() = wrapAngle(m.pose.z());
  // The covariance without the floors edgeCovariance() adds back.
  const double t = config_.min_sigma_translation, r = config_.min_sigma_rotation;
  m.covariance = (fused - diagonalCovariance(t, r)).cwiseMax(0.0);
  m.covariance.diagonal() = m.covariance.diagonal().cwiseMax(1e-12);
  return true;
}

void KeyframeOdometry::rebuildLocalMap() {
  local_map_.clear();
  const std::size_t k = keyframes_.size() - 1;
  const auto firstOf = [k](std::size_t count) { return k + 1 > count ? k + 1 - count : 0; };
  for (std::size_t j = firstOf(config_.refinement_keyframes); j <= k && config_.refinement_keyframes > 0; ++j)
    local_map_.insert(keyframes_[j].points, between(keyframes_[k].pose, keyframes_[j].pose));
  if (config_.wide_basin.enabled) {
    std::vector<PlacedScan> submap;
    for (std::size_t j = firstOf(config_.wide_basin.keyframes); j <= k; ++j)
      submap.push_back({keyframes_[j].points, between(keyframes_[k].pose, keyframes_[j].pose)});
    wide_basin_.setReference(submap);
  }
  local_map_stale_ = false;
}

CorrelativeMatch KeyframeOdometry::wideBasin(const std::vector<Eigen::Vector2d>& points, const Pose2& start,
                                             const Eigen::Matrix3d& covariance) {
  if (local_map_stale_) rebuildLocalMap();
  const WideBasinConfig& w = config_.wide_basin;
  const CorrelativeMatch c = wide_basin_.match(points, start, searchWindow(covariance, w.sigma_count, w.window));
  if (c.converged) ++wide_basin_moves_;
  return c;
}

bool KeyframeOdometry::refine(ScanMatch& m, const std::vector<Eigen::Vector2d>& points, const Pose2& prior) {
  if (local_map_stale_) rebuildLocalMap();
  const Refinement r = refineScan(local_map_, points, m.pose, prior, config_.refinement);
  if (!r.converged) return false;
  m.pose = r.pose;
  m.covariance = r.covariance;
  return true;
}

void KeyframeOdometry::placeOnMap(ScanMatch& m, bool refined, double score, const std::optional<Pose2>& odometry_motion,
                                  double timestamp, bool& outvoted) {
  const WideBasinConfig& w = config_.wide_basin;
  if (!refined) {
    // Without odometry nothing checks a pose the basin placed alone (see map_fallback): the prior stands.
    if (!odometry_motion || !(score >= w.fallback_min_score)) return;
    const double t = w.fallback_sigma_translation, r = w.fallback_sigma_rotation;
    m.covariance = diagonalCovariance(t, r);
  }
  m.converged = true;
  m.message.clear();
  // The same consensus as against a match: the odometry and constant velocity outvote a placement both contradict.
  if (odometry_motion && last_odometry_ && outvotedByPriors(m, *odometry_motion, timestamp)) {
    m = ScanMatch();
    outvoted = true;
    return;
  }
  ++placed_on_map_;
}

bool KeyframeOdometry::add(const ScanFrame& frame) {
  const bool refining = config_.refinement_keyframes > 0;
  const bool wide = config_.wide_basin.enabled;
  if (keyframes_.empty()) {
    matcher_.setReference(frame.scan);
    keyframes_.push_back({0, frame.timestamp, frame.scan, origin_, frame.odometry, {}});
    if (refining || wide)
      keyframes_.back().points = deskewedPoints(frame.scan, Pose2::Zero(), config_.timing, config_.refinement.max_range);
    local_map_stale_ = true;
    scans_.push_back({frame.timestamp, 0, Pose2::Zero(), true});
    last_odometry_ = frame.odometry;
    return true;
  }
  if (!timestampFollows(scans_.back().timestamp, frame.timestamp)) timed_ = false;  // scan order from here on
  const std::size_t k = keyframes_.size() - 1;
  const Keyframe& keyframe = keyframes_[k];
  // The odometry since the keyframe, where both scans have it.
  std::optional<Pose2> odometry_motion;
  if (frame.odometry && keyframe.odometry) odometry_motion = between(*keyframe.odometry, *frame.odometry);
  // A match from every prior; of those that converged and are not outvoted, the smallest residual's.
  const std::vector<Pose2> priors = motionPriors(frame);
  const Pose2 fallback = between(keyframe.pose, priors.front());
  Pose2 guess = fallback;
  ScanMatch m;
  bool outvoted = false;
  // The returns as they are (no motion known yet), for the wide basin.
  const std::vector<Eigen::Vector2d> returns =
      wide ? deskewedPoints(frame.scan, Pose2::Zero(), ScanTiming(), config_.refinement.max_range)
           : std::vector<Eigen::Vector2d>();
  const Pose2 last = scanPose(scans_.size() - 1);
  const std::optional<Pose2> constant = constantVelocityPrior(frame.timestamp);
  // The map's pose where PSM fails (map_fallback): around the odometry's prior; without odometry, the best of
  // every prior's window and the lost-track window.
  CorrelativeMatch placed;
  const auto offer = [&placed, &odometry_motion](const CorrelativeMatch& map) {
    if (!odometry_motion && map.converged && (!placed.converged || map.score > placed.score)) placed = map;
  };
  for (std::size_t i = 0; i < priors.size(); ++i) {
    const Pose2 prior = between(keyframe.pose, priors[i]);
    const bool from_odometry = i == 0 && frame.odometry && last_odometry_;
    // The window of a prior without odometry is constant velocity's uncertainty (standing still included).
    const Pose2 motion = from_odometry || !constant ? between(last, priors[i]) : between(last, *constant);
    const CorrelativeMatch map =
        wide ? wideBasin(returns, prior, priorCovariance(motion, from_odometry)) : CorrelativeMatch();
    if (from_odometry) placed = map;
    offer(map);
    const ScanMatch candidate = matcher_.match(frame.scan, map.converged ? map.pose : prior);
    if (!candidate.converged) continue;
    // The wide basin searched the map around the prior: a match that agrees with it, where the prior lays the
    // scan clearly worse on the map, has the map's vote against the priors.
    const WideBasinConfig& w = config_.wide_basin;
    const bool map_votes = map.converged &&
                           (candidate.pose.head<2>() - map.pose.head<2>()).norm() <= w.agreement_translation &&
                           std::abs(wrapAngle(candidate.pose.z() - map.pose.z())) <= w.agreement_rotation &&
                           map.score > wide_basin_.score(returns, prior) + w.vote_margin;
    if (!map_votes && odometry_motion && last_odometry_ &&
        outvotedByPriors(candidate, *odometry_motion, frame.timestamp)) {
      outvoted = true;
      continue;
    }
    if (!m.converged || candidate.mean_residual < m.mean_residual) {
      m = candidate;
      guess = prior;
    }
  }
  // Without odometry, before the prior stands: the lost-track window around standing still (a robot that
  // turned or drove farther than its last motion says, the keyframes of a log without odometry; it would
  // otherwise stay where it is, since constant velocity then predicts no motion).
  if (!m.converged && !outvoted && wide && !odometry_motion) {
    const Pose2 still = between(keyframe.pose, last);
    const WideBasinConfig& w = config_.wide_basin;
    const CorrelativeMatch map = wide_basin_.match(
        returns, still, SearchWindow{w.lost_window_translation, w.lost_window_translation, w.lost_window_rotation});
    const ScanMatch widest = map.converged ? matcher_.match(frame.scan, map.pose) : ScanMatch();
    offer(map);
    if (widest.converged) {
      m = widest;
      guess = still;
      ++widened_;
    }
  }
  // Where PSM failed from every prior, the map places the scan (WideBasinConfig::map_fallback): the wide
  // basin's pose refined against the local map below, or, where the log has odometry, standing alone where it
  // scores well enough.
  const bool on_map = !m.converged && !outvoted && config_.wide_basin.map_fallback && placed.converged;
  if (on_map) m.pose = placed.pose;  // refined from the first prior (guess) along degenerate directions
  // The sensor's velocity since the previous scan (its own frame), to deskew the returns with.
  std::vector<Eigen::Vector2d> points;
  bool refined = false;
  if (refining) {
    const Pose2 now = compose(keyframe.pose, m.converged || on_map ? m.pose : fallback);
    const double dt = frame.timestamp - scans_.back().timestamp;
    const Pose2 velocity = timed_ ? Pose2(between(last, now) / dt) : Pose2(Pose2::Zero());
    points = deskewedPoints(frame.scan, velocity, config_.timing, config_.refinement.max_range);
    refined = (m.converged || on_map) && refine(m, points, guess);
    if (refined) ++refined_;
  } else if (wide) {
    points = returns;
  }
  if (on_map) placeOnMap(m, refined, placed.score, odometry_motion, frame.timestamp, outvoted);
  if (!m.converged) ++(outvoted ? outvoted_ : failed_);
  // A match the odometry disputes (beyond the fusion gate) stands only where it lays the scan clearly better on
  // the map than the odometry does; where the map cannot tell them apart, the odometry stands.
  if (m.converged && wide && odometry_motion && last_odometry_ &&
      !(distance(m, *odometry_motion, priorCovariance(*odometry_motion, true)) <= config_.odometry_gate) &&
      !(wide_basin_.score(returns, m.pose) > wide_basin_.score(returns, *odometry_motion) + config_.wide_basin.dispute_margin)) {
    m = ScanMatch();
    ++disputed_;
  }
  if (m.converged) measurePriors(m, odometry_motion, frame.timestamp);
  const bool fused = m.converged && config_.fuse_odometry && odometry_motion && fuse(m, *odometry_motion);
  if (fused) ++fused_;
  const Pose2 relative = m.converged ? m.pose : fallback;
  scans_.push_back({frame.timestamp, k, relative, m.converged, fused, refined});
  last_odometry_ = frame.odometry;
  const bool far = relative.head<2>().norm() > config_.keyframe_distance || std::abs(relative.z()) > config_.keyframe_angle;
  if (!far) return false;  // a failed match keeps the keyframe: a stalled scanner must not drift
  // A new keyframe: this scan, linked to the previous keyframe by the match (or by the prior).
  const Eigen::Matrix3d covariance =
      m.converged ? edgeCovariance(m.covariance) : priorCovariance(relative, odometry_motion.has_value());
  constraints_.push_back({k, k + 1, relative, covariance, m.converged});
  if (m.converged && !fused && config_.fuse_odometry && odometry_motion) {
    PoseConstraint& c = constraints_.back();
    c.disputed = true;
    c.odometry = *odometry_motion;
    c.odometry_covariance = priorCovariance(*odometry_motion, true);
  }
  keyframes_.push_back(
      {scans_.size() - 1, frame.timestamp, frame.scan, compose(keyframe.pose, relative), frame.odometry, std::move(points)});
  local_map_stale_ = true;
  scans_.back().keyframe = k + 1;
  scans_.back().relative = Pose2::Zero();
  matcher_.setReference(frame.scan);
  return true;
}

std::vector<Pose2> KeyframeOdometry::trajectory() const {
  std::vector<Pose2> poses(scans_.size());
  for (std::size_t i = 0; i < scans_.size(); ++i) poses[i] = scanPose(i);
  return poses;
}

void KeyframeOdometry::setKeyframePoses(const std::vector<Pose2>& poses) {
  if (poses.size() != keyframes_.size())
    throw std::invalid_argument("setKeyframePoses: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(keyframes_.size()) + " keyframes");
  for (std::size_t k = 0; k < poses.size(); ++k) keyframes_[k].pose = poses[k];
  local_map_stale_ = true;
}

}  // namespace slam
}  // namespace polarscan
