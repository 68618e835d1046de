#include <polarscan/slam/loop_closure.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace polarscan {
namespace slam {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) throw std::invalid_argument(std::string("loop closure ") + name + " = " + std::to_string(value) +
                                       " is out of range (" + range + ")");
}
double largestTranslationSigma(const Eigen::Matrix3d& covariance) {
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
  require(guess_search_step > 0.0, "guess_search_step", guess_search_step, "> 0");
  require(guess_search_extent >= 0.0, "guess_search_extent", guess_search_extent, ">= 0");
  require(max_mean_residual > 0.0, "max_mean_residual", max_mean_residual, "> 0");
  require(min_overlap >= 0.0 && min_overlap <= 1.0, "min_overlap", min_overlap, "0 to 1");
  require(max_sigma_translation > 0.0, "max_sigma_translation", max_sigma_translation, "> 0");
  require(max_mahalanobis > 0.0, "max_mahalanobis", max_mahalanobis, "> 0");
  require(min_sigma_translation >= 0.0, "min_sigma_translation", min_sigma_translation, ">= 0");
  require(min_sigma_rotation >= 0.0, "min_sigma_rotation", min_sigma_rotation, ">= 0");
  local_map.validate();
  refinement.validate();
}

LoopClosureDetector::LoopClosureDetector(const LoopClosureConfig& config)
    : config_((config.validate(), config)), matcher_(config.matcher), local_map_(config.local_map) {}

std::vector<std::pair<std::size_t, Eigen::Matrix3d>> LoopClosureDetector::candidates(
    const std::vector<Keyframe>& keyframes, const std::vector<PoseConstraint>& odometry) const {
  std::vector<std::pair<std::size_t, Eigen::Matrix3d>> found;
  if (keyframes.size() <= config_.min_keyframe_gap) return found;
  const std::size_t k = keyframes.size() - 1;
  struct Candidate {
    std::size_t index;
    double distance;
    Eigen::Matrix3d covariance;
  };
  std::vector<Candidate> near;
  // The relative pose k in j and its covariance, composed backwards along the odometry constraints.
  Pose2 relative = Pose2::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t j = k; j-- > 0;) {
    const PoseConstraint& c = odometry[j];
    covariance = composeCovariance(c.relative, c.covariance, relative, covariance);
    relative = compose(c.relative, relative);
    if (k - j < config_.min_keyframe_gap) continue;
    const double sigma = largestTranslationSigma(covariance);
    const double radius = std::min(config_.search_radius + config_.sigma_count * sigma, config_.max_search_radius);
    const double distance = between(keyframes[j].pose, keyframes[k].pose).head<2>().norm();
    if (distance <= radius) near.push_back({j, distance, covariance});
  }
  std::stable_sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  std::vector<std::size_t> chosen;
  for (const Candidate& c : near) {
    if (found.size() >= config_.max_candidates) break;
    const bool crowded = std::any_of(chosen.begin(), chosen.end(), [&](std::size_t j) {
      return (j > c.index ? j - c.index : c.index - j) < config_.candidate_spacing;
    });
    if (crowded) continue;
    chosen.push_back(c.index);
    found.emplace_back(c.index, c.covariance);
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

bool LoopClosureDetector::verify(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to,
                                 const Eigen::Matrix3d& accumulated, LoopClosure& closure) {
  const Keyframe& reference = keyframes[from];
  const Keyframe& current = keyframes[to];
  const Pose2 guess = between(reference.pose, current.pose);
  const double sigma = largestTranslationSigma(accumulated);
  std::vector<Eigen::Vector2d> offsets{Eigen::Vector2d::Zero()};
  if (sigma > config_.guess_search_sigma) {
    const double extent = std::min(config_.guess_search_extent, 2.0 * sigma);
    const int steps = static_cast<int>(std::floor(extent / config_.guess_search_step));
    for (int ix = -steps; ix <= steps; ++ix)
      for (int iy = -steps; iy <= steps; ++iy)
        if (ix != 0 || iy != 0) offsets.emplace_back(ix * config_.guess_search_step, iy * config_.guess_search_step);
    std::stable_sort(offsets.begin() + 1, offsets.end(),
                     [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.norm() < b.norm(); });
  }
  matcher_.setReference(reference.scan);
  const double valid = static_cast<double>(std::min(reference.scan.validCount(), current.scan.validCount()));
  ++stats_.candidates;
  // The reason of the best-ranked rejection, counted once per candidate.
  std::size_t* rejected = &stats_.not_converged;
  for (const Eigen::Vector2d& offset : offsets) {
    const Pose2 start(guess.x() + offset.x(), guess.y() + offset.y(), guess.z());
    ScanMatch m = matcher_.match(current.scan, start);
    ++stats_.matches;
    ++closure.guesses;
    if (!m.converged) continue;
    if (!(m.mean_residual <= config_.max_mean_residual)) {
      rejected = &stats_.residual;
      continue;
    }
    if (static_cast<double>(m.used_bearings) < config_.min_overlap * valid) {
      rejected = &stats_.overlap;
      continue;
    }
    if (largestTranslationSigma(m.covariance) > config_.max_sigma_translation) {
      rejected = &stats_.covariance;
      continue;
    }
    const double t = config_.min_sigma_translation, r = config_.min_sigma_rotation;
    const auto floored = [&](const Eigen::Matrix3d& c) -> Eigen::Matrix3d {
      return c + Eigen::Vector3d(t * t, t * t, r * r).asDiagonal().toDenseMatrix();
    };
    Eigen::Matrix3d match_covariance = floored(m.covariance);
    Eigen::Vector3d e = m.pose - guess;
    e.z() = wrapAngle(e.z());
    const double d2 = e.dot((accumulated + match_covariance).ldlt().solve(e));
    if (!(d2 <= config_.max_mahalanobis)) {
      rejected = &stats_.inconsistent;
      continue;
    }
    if (config_.refinement_keyframes > 0 && !current.points.empty() && refine(keyframes, from, to, guess, m)) {
      ++stats_.refined;
      match_covariance = floored(m.covariance);
    }
    closure.constraint = {from, to, m.pose, match_covariance, true};
    closure.mean_residual = m.mean_residual;
    closure.mahalanobis = d2;
    ++stats_.accepted;
    return true;
  }
  ++*rejected;
  return false;
}

std::vector<LoopClosure> LoopClosureDetector::detect(const std::vector<Keyframe>& keyframes,
                                                     const std::vector<PoseConstraint>& odometry) {
  std::vector<LoopClosure> closures;
  if (keyframes.empty()) return closures;
  const std::size_t k = keyframes.size() - 1;
  for (const auto& candidate : candidates(keyframes, odometry)) {
    LoopClosure closure;
    if (verify(keyframes, candidate.first, k, candidate.second, closure))
      closures.push_back(closure);
  }
  return closures;
}

}  // namespace slam
}  // namespace polarscan
