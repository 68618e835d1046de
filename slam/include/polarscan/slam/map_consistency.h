#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include <polarscan/pointline/local_map.h>
#include <polarscan/slam/pose2.h>
#include <polarscan/pointline/scan_refinement.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of mapConsistency(). */
struct ConsistencyConfig {
  /** \brief Scans on each side of a scan (in sequence order) whose map it is measured against [scans];
    * default 3; range >= 1. */
  std::size_t neighbours = 3;
  /** \brief The map of those scans. */
  LocalMapConfig local_map;
  /** \brief Returns farther than this from a line of the map count as unmatched, not in the mean [m]; default
    * 0.1; range > 0. */
  double max_distance = 0.1;
  /** \brief The refinement of each scan against that map, from its pose (the shift it makes). */
  RefinementConfig refinement;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief How well a set of poses lays the scans on top of each other. */
struct MapConsistency {
  /** \brief Mean distance of the matched returns to their lines [m] (NaN when none matched). */
  double mean_distance = std::numeric_limits<double>::quiet_NaN();
  std::size_t matched = 0;  ///< returns within max_distance of a line
  std::size_t returns = 0;  ///< returns of the scans measured
  std::size_t scans = 0;    ///< scans measured (those with `neighbours` scans on both sides)
  /** \brief Mean distance by which refineScan() against the same map moves a scan's pose, over the scans
    * where it converged [m] (NaN when none): how far the others' returns say the pose is off. */
  double mean_shift_translation = std::numeric_limits<double>::quiet_NaN();
  double mean_shift_rotation = std::numeric_limits<double>::quiet_NaN();  ///< the same for the rotation [rad]
  std::size_t refined = 0;  ///< scans whose refinement converged
};

/** \brief Leave-one-out map consistency of a trajectory: every scan's returns (`points[i]`, sensor frame [m])
  * against the LocalMap of its `neighbours` predecessors and successors, all placed by `poses` (world frame).
  * A pose error moves a scan off the lines of the others, so the better the poses, the smaller the mean
  * distance: a measure of a trajectory that needs no ground truth, and of a ground truth against the scans.
  * Each scan is also refined against that map from its pose: the mean shift is the pose error the others'
  * returns show directly.
  * \throws std::invalid_argument when the counts differ or for parameters out of range. */
MapConsistency mapConsistency(const std::vector<std::vector<Eigen::Vector2d>>& points, const std::vector<Pose2>& poses,
                              const ConsistencyConfig& config = ConsistencyConfig());

}  // namespace slam
}  // namespace polarscan
