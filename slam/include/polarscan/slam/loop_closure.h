#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/correlative/correlative_scan_matcher.h>
#include <polarscan/slam/keyframe_odometry.h>
#include <polarscan/pointline/local_map.h>
#include <polarscan/pointline/scan_refinement.h>
#include <polarscan/slam/scan_matcher.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of loop closure search and verification (defaults measured in docs/slam.md). */
struct LoopClosureConfig {
  /** \brief The verifying matcher (PSM, or the robust pipeline). */
  ScanMatcherConfig matcher;
  /** \brief A keyframe is a candidate when its estimated distance is under this plus sigma_count times the
    * accumulated translation uncertainty [m]; default 2; range > 0. */
  double search_radius = 2.0;
  /** \brief Standard deviations of the accumulated uncertainty added to search_radius [sigma]; default 3;
    * range >= 0. */
  double sigma_count = 3.0;
  /** \brief Largest search radius, however uncertain [m]; default 25 (the window's largest); range >=
    * search_radius. */
  double max_search_radius = 25.0;
  /** \brief Candidates lie at least this many keyframes back (1 would repeat the odometry edge)
    * [keyframes]; default 2; range >= 2. */
  std::size_t min_keyframe_gap = 2;
  /** \brief Candidates verified per new keyframe, nearest first [keyframes]; default 5; range >= 1. */
  std::size_t max_candidates = 5;
  /** \brief Chosen candidates lie at least this many keyframes apart (spread along the path)
    * [keyframes]; default 3; range >= 1. */
  std::size_t candidate_spacing = 3;
  /** \brief Above this translation uncertainty of the graph's guess [m], the candidate is searched by branch
    * and bound (Hess et al. 2016, Section V) over its submap in a window of the uncertainty, at least
    * min_window_*, and PSM verifies from the best pose; at or below it, PSM verifies from the guess alone;
    * default 0.25 (PSM converges from about 0.5 m); range > 0. */
  double guess_search_sigma = 0.25;
  /** \brief The branch and bound search (grid 10 cm, sigma 10 cm, depth 7: 6.4 m blocks; min_score 0.55). A
    * candidate whose submap another candidate of the same keyframe shares is searched once. */
  CorrelativeMatcherConfig correlative = defaultCorrelative();
  /** \brief Keyframes of a candidate's submap, centred on it [keyframes]; default 10; range >= 1. */
  std::size_t submap_keyframes = 10;
  /** \brief Half-widths of the search window, sigma_count times the accumulated uncertainty, within these
    * bounds: translation 7 to 25 m, rotation 30 to 60 deg. */
  WindowBounds window{7.0, 25.0, 30.0 * M_PI / 180.0, 60.0 * M_PI / 180.0};
  /** \brief Standard deviations of the branch and bound's pose, which PSM must stay near (the Mahalanobis
    * gate) [m], [rad]; defaults 0.1 and 2 deg (a few cells and angular steps); range > 0. */
  double search_sigma_translation = 0.1;
  double search_sigma_rotation = 2.0 * M_PI / 180.0;
  /** \brief Submap grids kept between keyframes (rebuilt after an optimisation) [submaps]; default 64; range
    * >= 1. */
  std::size_t submap_cache = 64;
  /** \brief The uncertainty of a candidate is the smaller of the odometry's and the smallest along the paths of
    * odometry and confirmed closures between it and the new keyframe. A closure is confirmed when it spans at
    * least submap_keyframes (a loop, not the same pass) and the optimised graph kept it within this whitened
    * residual. Such candidates are verified from the graph's guess first, and searched by branch and bound
    * (over shortcut_window) only where that fails; their search radius stays the odometry's [sigma]; default
    * 3.37 (chi^2 11.34, p = 0.01 with 3 dof); range > 0. */
  double confirm_residual = 3.37;
  /** \brief Bounds of the search window of a candidate placed through confirmed closures, where PSM from the
    * guess failed: translation 2 to 7 m, rotation 15 to 30 deg (sigma_count times that path's uncertainty;
    * the minimum covers closures more certain than they are, the maximum is `window`'s minimum). */
  WindowBounds shortcut_window{2.0, 7.0, 15.0 * M_PI / 180.0, 30.0 * M_PI / 180.0};
  /** \brief Gate: largest mean range residual of the match [m]; default 0.05; range > 0. */
  double max_mean_residual = 0.05;
  /** \brief Gate: fewest bearings used, as a share of the valid bearings of the sparser scan
    * [fraction]; default 0.4; range [0, 1]. */
  double min_overlap = 0.4;
  /** \brief Gate: largest translation standard deviation of PSM's covariance [m]; default 0.08; range > 0.
    * PSM's covariance holds its errors (docs/evaluation.md: NEES 38 -> 5.9, its sigmas about 2.5 times
    * what they were) and opens along a corridor's axis: the old gate, 0.03, scaled by that. At 0.03 the
    * closures along the Radish infinite-corridor were rejected (ATE 8.5 m); there 0.06 / 0.08 / 0.1 / 0.2
    * give 2.68 / 1.34 / 4.47 / 0.84 m (which closures land: a coin), the indoor logs the same at each. */
  double max_sigma_translation = 0.08;
  /** \brief Gate: the squared Mahalanobis distance between the match and its guess under the sum of the
    * accumulated and the match covariance [chi^2, 3 dof]; default 16.27 (p = 0.001); range > 0. */
  double max_mahalanobis = 16.27;
  /** \brief Floors of the closure's standard deviations (as OdometryConfig's) [m], [rad]; default 0.01,
    * 0.25 deg; range >= 0. */
  double min_sigma_translation = 0.01;
  double min_sigma_rotation = 0.25 * M_PI / 180.0;
  /** \brief A closure that passed the gates is refined against a local map of this many keyframes centred on
    * the earlier one (its neighbours along the path, placed by their current estimates), when the keyframes
    * carry their points (OdometryConfig::refinement_keyframes > 0) [keyframes]; default 5; range >= 0 (0:
    * PSM's match stands). */
  std::size_t refinement_keyframes = 5;
  /** \brief The local map of that refinement. */
  LocalMapConfig local_map;
  /** \brief The refinement of closures. */
  RefinementConfig refinement;
  /** \brief Where PSM against the candidate's keyframe fails from the pose branch and bound found, accept the
    * closure when the refinement against the local map (refinement_keyframes) from that pose converges: a
    * crowd, or a view that one keyframe covers too little of, leaves PSM too few bearings, the map enough
    * lines; default true (false: PSM must converge; Radish belgioioso 0.55 m ATE, acapulco 0.41 m, csail
    * 0.16 m, against 0.10, 0.33 and 0.11 m with it). */
  bool verify_by_map = true;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
  /** \brief The branch and bound's defaults. */
  static CorrelativeMatcherConfig defaultCorrelative();
};

/** \brief One verified candidate. */
struct LoopClosure {
  PoseConstraint constraint;  ///< from = the earlier keyframe; matched true
  double mean_residual = 0.0;  ///< [m]
  double mahalanobis = 0.0;    ///< squared, against the guess [chi^2]
  double score = 0.0;          ///< the branch and bound's score (0: verified from the graph's guess)
};

/** \brief Counts of what the detector did, by outcome. */
struct LoopClosureStats {
  std::size_t candidates = 0;  ///< verified candidates
  std::size_t accepted = 0;
  std::size_t searches = 0;    ///< searched by branch and bound
  std::size_t score = 0;       ///< rejected: no pose of the window scored the correlative min_score
  std::size_t not_converged = 0;
  std::size_t residual = 0;    ///< rejected by max_mean_residual
  std::size_t overlap = 0;     ///< rejected by min_overlap
  std::size_t covariance = 0;  ///< rejected by max_sigma_translation
  std::size_t inconsistent = 0;  ///< rejected by max_mahalanobis
  std::size_t matches = 0;     ///< PSM runs
  std::size_t refined = 0;     ///< accepted closures refined against a local map
  std::size_t by_map = 0;      ///< accepted by the refinement where PSM failed (verify_by_map)
  std::size_t shortcuts = 0;   ///< candidates whose uncertainty came through a confirmed closure
};

/** \brief Loop closure detection and verification for the newest keyframe.
  *
  * Candidates: earlier keyframes whose estimated position lies within search_radius + sigma_count sigma of
  * it, sigma from the covariance accumulated along the odometry constraints between the two (first-order
  * propagation), or through confirmed closures where that is smaller (confirm_residual). The nearest
  * max_candidates, candidate_spacing apart, are verified: the scan is matched against the candidate's from
  * the estimated relative pose; where sigma exceeds guess_search_sigma, the
  * scan is first searched by branch and bound over the submap around the candidate (a window of at least
  * +-7 m / +-30 deg) and matched from the best pose against the submap's keyframe nearest to it. A match
  * passes when it converged, its mean residual, overlap and covariance are within their gates and it agrees
  * with its guess (Mahalanobis gate).
  */
class LoopClosureDetector {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit LoopClosureDetector(const LoopClosureConfig& config = LoopClosureConfig());

  /** \brief Searches closures of the last of `keyframes`; `odometry` holds constraint k -> k + 1 at index k. */
  std::vector<LoopClosure> detect(const std::vector<Keyframe>& keyframes, const std::vector<PoseConstraint>& odometry);

  /** \brief A candidate: the earlier keyframe and the covariance of the new one relative to it along the
    * odometry, and where a path through confirmed closures is shorter, that path's covariance. */
  struct Candidate {
    std::size_t index = 0;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< along the odometry [m^2, rad^2]
    bool shortcut = false;  ///< a path through confirmed closures is more certain
    Eigen::Matrix3d through = Eigen::Matrix3d::Zero();     ///< its covariance [m^2, rad^2]
  };
  /** \brief The candidates of the last keyframe (no matching). */
  std::vector<Candidate> candidates(const std::vector<Keyframe>& keyframes,
                                    const std::vector<PoseConstraint>& odometry) const;

  const LoopClosureStats& stats() const { return stats_; }
  /** \brief The keyframe poses changed (an optimisation): the cached submap grids are rebuilt when next used. */
  void posesChanged() { ++epoch_; }
  /** \brief A closure the optimisation kept: a path for the uncertainty of later candidates (confirm_residual). */
  void confirm(const PoseConstraint& closure);
  const LoopClosureConfig& getConfig() const { return config_; }

 private:
  /** \brief Searches `candidate` for keyframe `to` (branch and bound where the guess is uncertain, once per
    * submap in `anchors`; first from the guess where a confirmed closure places it) and verifies the result;
    * true with `closure` set when accepted. */
  bool search(const std::vector<Keyframe>& keyframes, const Candidate& candidate, std::size_t to,
              std::vector<std::size_t>& anchors, LoopClosure& closure);
  /** \brief PSM from `guess` (keyframe `to` in `from`'s frame, of covariance `guess_covariance`), the gates
    * and the refinement; `searched`: the guess is branch and bound's (verify_by_map). */
  bool verify(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to, const Pose2& guess,
              const Eigen::Matrix3d& guess_covariance, bool searched, LoopClosure& closure);
  /** \brief The keyframe a submap around candidate `from` is anchored at: submaps start every half submap, so
    * that the candidates of consecutive keyframes share their grids. */
  std::size_t anchorOf(std::size_t from, std::size_t to) const;
  /** \brief The branch and bound matcher of the submap around `from` (cached), and the submap's keyframes. */
  const CorrelativeScanMatcher& submap(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to,
                                       std::size_t& first, std::size_t& last);
  /** \brief Refines the closure's match `m` of keyframe `to` against the local map around `from` (from the
    * graph's `guess` along degenerate directions); true when the refinement converged (then `m` holds it). */
  bool refine(const std::vector<Keyframe>& keyframes, std::size_t from, std::size_t to, const Pose2& guess,
              ScanMatch& m);

  LoopClosureConfig config_;
  ScanMatcher matcher_;
  LoopClosureStats stats_;
  LocalMap local_map_;
  /** \brief A submap grid: its keyframes [first, last), the epoch it was built in, when it was last used. */
  struct CachedSubmap {
    std::size_t first = 0, last = 0, epoch = 0, used = 0;
    std::shared_ptr<CorrelativeScanMatcher> matcher;
  };
  std::map<std::size_t, CachedSubmap> submaps_;
  /** \brief The confirmed closures by each of their keyframes. */
  std::map<std::size_t, std::vector<PoseConstraint>> confirmed_;
  std::size_t epoch_ = 0;
  std::size_t uses_ = 0;
};

}  // namespace slam
}  // namespace polarscan
