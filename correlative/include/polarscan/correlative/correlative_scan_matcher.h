#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/correlative/max_grid_pyramid.h>
#include <polarscan/correlative/probability_grid.h>

namespace polarscan {

/** \brief Parameters of the correlative scan matcher. */
struct CorrelativeMatcherConfig {
  /** \brief The reference's probability grid. */
  ProbabilityGridConfig grid;
  /** \brief Levels of the branch and bound; the coarsest block is 2^(depth - 1) cells (default 7: 64 cells,
    * 3.2 m at 5 cm) [levels]; range 1 to 16. A window wider than the coarsest block only adds root
    * candidates; a deeper pyramid costs memory (depth bytes per cell). */
  int depth = 7;
  /** \brief Returns of the matched scan farther than this from its sensor are not used [m]: they set the
    * angular step (Hess et al. 2016, Eq. (7)) and are few; default 30; range > 0. */
  double max_range = 30.0;
  /** \brief Best score below which the match fails: mean probability of the returns in the reference's grid
    * (Olson 2009, Eq. (4) with a Gaussian kernel) [fraction]; default 0.3; range [0, 1]. */
  double min_score = 0.3;
  /** \brief Angular step of the search [rad]; default 0: from the returns, the step that moves the farthest
    * used return by one cell (Hess et al. 2016, Eq. (7)); range >= 0. */
  double angular_step = 0.0;
  /** \brief The score of a pose loses this per squared metre of translation from the guess, so that of poses
    * the scan cannot tell apart (a corridor's axis) the nearest wins [1/m^2]; default 0 (none); range >= 0.
    * The bound of a block uses its pose nearest the guess, so the search stays exact. */
  double translation_penalty = 0.0;
  /** \brief The same per squared radian of rotation [1/rad^2]; default 0; range >= 0. */
  double rotation_penalty = 0.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The poses searched: the guess plus up to +-x, +-y [m] and +-theta [rad]. */
struct SearchWindow {
  double x = 0.5;
  double y = 0.5;
  double theta = 0.35;
};

/** \brief The outcome of a correlative search. */
struct CorrelativeMatch {
  /** \brief The best pose of the scan in the reference frame [m, m, rad] (the guess when it failed). */
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  /** \brief Its score: the returns' mean probability in the grid [0, 1], less the distance penalty. */
  double score = 0.0;
  bool converged = false;
  /** \brief Why it failed; empty when it converged. */
  std::string message;
  /** \brief Returns scored (after the range cap and one per cell). */
  std::size_t points = 0;
  /** \brief Poses scored, at every level (the cost of the search). */
  std::size_t evaluated = 0;
};

/** \brief Real-time correlative scan matching (Olson, ICRA 2009) with the exact branch and bound of Hess et al.
  * (ICRA 2016, Section V): the pose in a window around a guess that maximises the mean probability of a
  * scan's returns in the reference's ProbabilityGrid, searched at the grid's resolution and an angular step
  * that moves the farthest return by one cell. The search is exhaustive in effect (the same optimum as
  * scoring every pose) but scores only the blocks whose bound can beat the best found: windows of metres and
  * tens of degrees, where PSM and ICP need a guess within decimetres. Its pose is quantised by the grid; a
  * local matcher (PSM, point-to-line) refines it.
  *
  * Thread safety: match() is const and may run from several threads on one reference.
  */
class CorrelativeScanMatcher {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit CorrelativeScanMatcher(const CorrelativeMatcherConfig& config = CorrelativeMatcherConfig());

  /** \brief Builds the grid and its pyramid from the reference scans (grid frame = the frame of their
    * poses). */
  void setReference(const std::vector<PlacedScan>& scans);
  bool hasReference() const { return static_cast<bool>(pyramid_); }
  /** \brief The reference's grid; only after setReference(). */
  const ProbabilityGrid& grid() const { return *grid_; }

  /** \brief The best pose of `points` (the scan's returns in its sensor frame [m]) within `window` around
    * `guess` (the scan's pose in the grid frame). Never throws: a failure (no reference, no usable return, a
    * non-finite guess or window, no pose scoring min_score) has converged false, a message and the guess. */
  CorrelativeMatch match(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& guess,
                         const SearchWindow& window) const;

  /** \brief The score of `points` at `pose`, without the distance penalty: the mean probability of the
    * returns within max_range, one per cell as match() takes them [0, 1]; 0 without a reference or return. */
  double score(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& pose) const;

  const CorrelativeMatcherConfig& getConfig() const { return config_; }

 private:
  /** \brief The returns match() scores (range cap, one per cell) and the farthest one's range. */
  std::vector<Eigen::Vector2d> usedReturns(const std::vector<Eigen::Vector2d>& points, double& farthest) const;

  CorrelativeMatcherConfig config_;
  std::shared_ptr<const ProbabilityGrid> grid_;
  std::shared_ptr<const MaxGridPyramid> pyramid_;
};

}  // namespace polarscan
