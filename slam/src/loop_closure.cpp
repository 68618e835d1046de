#include <polarscan/slam/loop_closure.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <polarscan/common/parameter_range.h>

namespace polarscan {
namespace slam {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) throwOutOfRange("loop closure", name, value, range);
}
double largestTranslationSigma(const Eigen::Matrix3d& covariance) {
  if (!covariance.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>());
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}
}  // namespace

void LoopClosureConfig::validate() const {
  require(search_radius > 0.0, "search_radius", search_radius, "> 0");
  require(sigma_count >= 0.0, "sigma_count", sigma_count, ">= 0");
  require(max_search_radius >= search_radius, "max_search_radius", max_search_radius, ">= search_radius");
  require(min_keyframe_gap >= 2, "min_keyframe_gap", static_cast<double>(min_keyframe_gap), ">= 2");
  require(max_candidates >= 1, "max_candidates", static_cast<double>(max_candidates), ">= 1");
  require(candidate_spacing >= 1, "candidate_spacing", static_cast<double>(candidate_spacing), ">= 1");
  require(guess_search_sigma > 0.0, "guess_search_sigma", guess_search_sigma, "> 0");
  correlative.validate();
  require(submap_keyframes >= 1, "submap_keyframes", static_cast<double>(submap_keyframes), ">= 1");
  window.validate("loop closure");
  shortcut_window.validate("loop closure shortcut");
  require(search_sigma_translation > 0.0, "search_sigma_translation", search_sigma_translation, "> 0");
  require(search_sigma_rotation > 0.0, "search_sigma_rotation", search_sigma_rotation, "> 0");
  require(submap_cache >= 1, "submap_cache", static_cast<double>(submap_cache), ">= 1");
  require(confirm_residual > 0.0, "confirm_residual", confirm_residual, "> 0");
  require(max_mean_residual > 0.0, "max_mean_residual", max_mean_residual, "> 0");
  require(min_overlap >= 0.0 && min_overlap <= 1.0, "min_overlap", min_overlap, "0 to 1");
  require(max_sigma_translation > 0.0, "max_sigma_translation", max_sigma_translation, "> 0");
  require(max_mahalanobis > 0.0, "max_mahalanobis", max_mahalanobis, "> 0");
  require(min_sigma_translation >= 0.0, "min_sigma_translation", min_sigma_translation, ">= 0");
  require(min_sigma_rotation >= 0.0, "min_sigma_rotation", min_sigma_rotation, ">= 0");
  local_map.validate();
  refinement.validate();
}

CorrelativeMatcherConfig LoopClosureConfig::defaultCorrelative() {
  CorrelativeMatcherConfig m;
  m.grid.resolution = 0.1;  // PSM refines it: 10 cm halves the angles and quarters the grid of 5 cm
  m.grid.sigma = 0.1;
  m.depth = 7;              // 6.4 m blocks: a 25 m window is 8 x 8 roots per angle
  m.min_score = 0.55;
  return m;
}

LoopClosureDetector::LoopClosureDetector(const LoopClosureConfig& config)
    : config_((config.validate(), config)), matcher_(config.matcher), local_map_(config.local_map) {}

std::vector<LoopClosureDetector::Candidate> LoopClosureDetector::candidates(
    const std::vector<Keyframe>& keyframes, const std::vector<PoseConstraint>& odometry) const {
  std::vector<Candidate> found;
  if (keyframes.size() <= config_.min_keyframe_gap) return found;
  const std::size_t k = keyframes.size() - 1;
  // The relative pose of k in each j and its covariance, composed backwards along the odometry constraints.
  std::vector<Pose2> relative(k + 1, Pose2::Zero());
  std::vector<Eigen::Matrix3d> covariance(k + 1, Eigen::Matrix3d::Zero());
  for (std::size_t j = k; j-- > 0;) {
    const PoseConstraint& c = odometry[j];
    covariance[j] = composeCovariance(c.relative, c.covariance, relative[j + 1], covariance[j + 1]);
    relative[j] = compose(c.relative, relative[j + 1]);
  }
  // Shorter through confirmed closures: the smallest uncertainty of k in j along the paths of odometry and
  // confirmed closure edges, searched outwards from k (Dijkstra by the largest translation sigma) as far as
  // it stays within guess_search_sigma.
  std::vector<bool> shortcut(k + 1, false);
  std::vector<Eigen::Matrix3d> through = covariance;
  if (!confirmed_.empty()) {
    struct Reached {
      double sigma;
      std::size_t node;
      Pose2 relative;  // k in node
      Eigen::Matrix3d covariance;
      bool operator<(const Reached& other) const { return sigma > other.sigma; }  // smallest first
    };
    std::vector<bool> settled(k + 1, false);
    std::priority_queue<Reached> open;
    open.push({0.0, k, Pose2::Zero(), Eigen::Matrix3d::Zero()});
    const auto step = [&](const Reached& r, std::size_t node, const Pose2& edge, const Eigen::Matrix3d& edge_cov,
                          bool forward) {  // edge: r.node in node (forward) or node in r.node
      if (node > k || settled[node]) return;
      const Pose2 hop = forward ? edge : inversePlanarPose(edge);
      const Eigen::Matrix3d hop_cov = forward ? edge_cov : inverseCovariance(edge, edge_cov);
      const Eigen::Matrix3d c = composeCovariance(hop, hop_cov, r.relative, r.covariance);
      const double sigma = largestTranslationSigma(c);
      if (sigma <= config_.guess_search_sigma) open.push({sigma, node, compose(hop, r.relative), c});
    };
    while (!open.empty()) {
      const Reached r = open.top();
      open.pop();
      if (settled[r.node]) continue;
      settled[r.node] = true;
      if (r.node < k && r.sigma < largestTranslationSigma(covariance[r.node])) {
        through[r.node] = r.covariance;
        shortcut[r.node] = true;
      }
      if (r.node > 0) step(r, r.node - 1, odometry[r.node - 1].relative, odometry[r.node - 1].covariance, true);
      if (r.node < k) step(r, r.node + 1, odometry[r.node].relative, odometry[r.node].covariance, false);
      const auto links = confirmed_.find(r.node);
      if (links == confirmed_.end()) continue;
      for (const PoseConstraint& c : links->second)
        if (c.to == r.node)
          step(r, c.from, c.relative, c.covariance, true);
        else
          step(r, c.to, c.relative, c.covariance, false);
    }
  }
  std::vector<std::pair<Candidate, double>> near;  // with the distance
  for (std::size_t j = k; j-- > 0;) {
    if (k - j < config_.min_keyframe_gap) continue;
    const double sigma = largestTranslationSigma(covariance[j]);
    const double radius = std::min(config_.search_radius + config_.sigma_count * sigma, config_.max_search_radius);
    const double distance = between(keyframes[j].pose, keyframes[k].pose).head<2>().norm();
    if (distance <= radius) near.push_back({{j, covariance[j], shortcut[j], through[j]}, distance});
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  for (const auto& c : near) {
    if (found.size() >= config_.max_candidates) break;
    const bool crowded = std::any_of(found.begin(), found.end(), [&](const Candidate& f) {
      return (f.index > c.first.index ? f.index - c.first.index : c.first.index - f.index) < config_.candidate_spacing;
    });
    if (!crowded) found.push_back(c.first);
  }
  return found;
}

bool LoopClosureDetector::refine(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to,
                                 const Pose2& guess, ScanMatch& m) {
  const std::size_t half = config_.refinement_keyframes / 2;
  const std::size_t first = from > half ? from - half : 0;
  const std::size_t last = std::min(first + config_.refinement_keyframes, to);  // keyframes before `to` only
  local_map_.clear();
  for (std::size_t j = first; j < last; ++j)
    local_map_.insert(keyframes[j].points, between(keyframes[from].pose, keyframes[j].pose));
  const Refinement r = refineScan(local_map_, keyframes[to].points, m.pose, guess, config_.refinement);
  if (!r.converged) return false;
  m.pose = r.pose;
  m.covariance = r.covariance;
  return true;
}

const CorrelativeScanMatcher& LoopClosureDetector::submap(const std::vector<Keyframe>& keyframes, std::size_t from,
                                                           std::size_t to, std::size_t& first, std::size_t& last) {
  const std::size_t half = config_.submap_keyframes / 2;
  first = from > half ? from - half : 0;
  last = std::min(first + config_.submap_keyframes, to + 1 - config_.min_keyframe_gap);  // none near `to`
  CachedSubmap& cached = submaps_[from];
  cached.used = ++uses_;
  if (!cached.matcher || cached.epoch != epoch_ || cached.first != first || cached.last != last) {
    std::vector<PlacedScan> scans;
    for (std::size_t j = first; j < last; ++j)
      scans.push_back({keyframes[j].points, between(keyframes[from].pose, keyframes[j].pose)});
    cached.matcher = std::make_shared<CorrelativeScanMatcher>(config_.correlative);
    cached.matcher->setReference(scans);
    cached.first = first;
    cached.last = last;
    cached.epoch = epoch_;
  }
  const std::shared_ptr<CorrelativeScanMatcher> matcher = cached.matcher;
  if (submaps_.size() > config_.submap_cache) {  // the least recently used goes
    auto oldest = submaps_.begin();
    for (auto it = submaps_.begin(); it != submaps_.end(); ++it)
      if (it->second.used < oldest->second.used) oldest = it;
    submaps_.erase(oldest);
  }
  return *matcher;
}

std::size_t LoopClosureDetector::anchorOf(std::size_t from, std::size_t to) const {
  const std::size_t stride = std::max<std::size_t>(1, config_.submap_keyframes / 2);
  return std::min((from + stride / 2) / stride * stride, to - config_.min_keyframe_gap);
}

bool LoopClosureDetector::search(const std::vector<Keyframe>& keyframes, const Candidate& candidate, std::size_t to,
                                 std::vector<std::size_t>& anchors, LoopClosure& closure) {
  const std::size_t from = candidate.index;
  const Eigen::Matrix3d& accumulated = candidate.covariance;
  const Pose2 guess = between(keyframes[from].pose, keyframes[to].pose);
  const bool uncertain = largestTranslationSigma(accumulated) > config_.guess_search_sigma && !keyframes[to].points.empty();
  const std::size_t anchor = anchorOf(from, to);
  const bool submap_searched = std::find(anchors.begin(), anchors.end(), anchor) != anchors.end();
  if (!candidate.shortcut && uncertain && submap_searched) return false;  // another candidate searched it
  ++stats_.candidates;
  // Placed through a confirmed closure: PSM from the graph's guess; where that fails and the odometry alone
  // would have searched, branch and bound over the (smaller) window of the closures' uncertainty.
  if (candidate.shortcut) {
    ++stats_.shortcuts;
    if (verify(keyframes, from, to, guess, candidate.through, false, closure)) return true;
    if (!uncertain || submap_searched) return false;
  } else if (!uncertain) {
    return verify(keyframes, from, to, guess, accumulated, false, closure);
  }
  // Metres of drift: the best pose in the submap around `from` over a window of the uncertainty.
  ++stats_.searches;
  anchors.push_back(anchor);
  std::size_t first = 0, last = 0;
  const CorrelativeScanMatcher& matcher = submap(keyframes, anchor, to, first, last);
  const SearchWindow window = candidate.shortcut
                                  ? searchWindow(candidate.through, config_.sigma_count, config_.shortcut_window)
                                  : searchWindow(accumulated, config_.sigma_count, config_.window);
  const CorrelativeMatch found =
      matcher.match(keyframes[to].points, between(keyframes[anchor].pose, keyframes[to].pose), window);
  if (!found.converged) {
    ++stats_.score;
    return false;
  }
  // PSM against the submap's keyframe nearest to the pose found, from it.
  std::size_t nearest = anchor;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = first; j < last; ++j) {
    const double d = (between(keyframes[anchor].pose, keyframes[j].pose).head<2>() - found.pose.head<2>()).norm();
    if (d < best) {
      best = d;
      nearest = j;
    }
  }
  const Pose2 start = compose(between(keyframes[nearest].pose, keyframes[anchor].pose), found.pose);
  const double t = config_.search_sigma_translation, r = config_.search_sigma_rotation;
  closure.score = found.score;
  return verify(keyframes, nearest, to, start, diagonalCovariance(t, r), true, closure);
}

bool LoopClosureDetector::verify(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to,
                                 const Pose2& guess, const Eigen::Matrix3d& guess_covariance, bool searched,
                                 LoopClosure& closure) {
  const Keyframe& reference = keyframes[from];
  const Keyframe& current = keyframes[to];
  matcher_.setReference(reference.scan);
  const double valid = static_cast<double>(std::min(reference.scan.validCount(), current.scan.validCount()));
  const auto reject = [](std::size_t& count) {
    ++count;
    return false;
  };
  ScanMatch m = matcher_.match(current.scan, guess);
  ++stats_.matches;
  // Where PSM against the one keyframe failed from a pose that branch and bound found on the submap, the
  // point-to-line refinement against the local map from that pose verifies it (a crowd or a partial view
  // that leaves the single keyframe too little to match).
  bool by_map = false;
  if (!m.converged && searched && config_.verify_by_map && config_.refinement_keyframes > 0 &&
      !current.points.empty()) {
    m.pose = guess;
    by_map = refine(keyframes, from, to, guess, m);
  }
  if (!m.converged && !by_map) return reject(stats_.not_converged);
  if (!by_map && !(m.mean_residual <= config_.max_mean_residual)) return reject(stats_.residual);
  if (!by_map && static_cast<double>(m.used_bearings) < config_.min_overlap * valid) return reject(stats_.overlap);
  if (!(largestTranslationSigma(m.covariance) <= config_.max_sigma_translation)) return reject(stats_.covariance);
  const double t = config_.min_sigma_translation, r = config_.min_sigma_rotation;
  const auto floored = [&](const Eigen::Matrix3d& c) -> Eigen::Matrix3d {
    return c + diagonalCovariance(t, r);
  };
  Eigen::Matrix3d match_covariance = floored(m.covariance);
  Eigen::Vector3d e = m.pose - guess;
  e.z() = wrapAngle(e.z());
  const double d2 = e.dot((guess_covariance + match_covariance).ldlt().solve(e));
  if (!(d2 <= config_.max_mahalanobis)) return reject(stats_.inconsistent);
  if (by_map) {
    ++stats_.by_map;
  } else if (config_.refinement_keyframes > 0 && !current.points.empty() && refine(keyframes, from, to, guess, m)) {
    ++stats_.refined;
    match_covariance = floored(m.covariance);
  }
  // The pose graph takes positive definite covariances only (a refinement along a degenerate direction).
  if (Eigen::LLT<Eigen::Matrix3d>(match_covariance).info() != Eigen::Success) return reject(stats_.covariance);
  closure.constraint = {from, to, m.pose, match_covariance, true};
  closure.mean_residual = m.mean_residual;
  closure.mahalanobis = d2;
  ++stats_.accepted;
  return true;
}

void LoopClosureDetector::confirm(const PoseConstraint& closure) {
  if (closure.to - closure.from < config_.submap_keyframes) return;  // the same pass: no loop
  confirmed_[closure.from].push_back(closure);
  confirmed_[closure.to].push_back(closure);
}

std::vector<LoopClosure> LoopClosureDetector::detect(const std::vector<Keyframe>& keyframes,
                                                     const std::vector<PoseConstraint>& odometry) {
  std::vector<LoopClosure> closures;
  if (keyframes.empty()) return closures;
  const std::size_t k = keyframes.size() - 1;
  std::vector<std::size_t> anchors;  // submaps searched by branch and bound for this keyframe, each once
  for (const Candidate& candidate : candidates(keyframes, odometry)) {
    LoopClosure closure;
    if (search(keyframes, candidate, k, anchors, closure)) closures.push_back(closure);
  }
  return closures;
}

}  // namespace slam
}  // namespace polarscan
