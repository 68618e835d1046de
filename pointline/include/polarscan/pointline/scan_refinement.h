#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/pointline/local_map.h>

namespace polarscan {

/** \brief Parameters of the point-to-line refinement of a scan against a LineField (a LocalMap, ScanLines). */
struct RefinementConfig {
  /** \brief Gauss-Newton iterations at most (each re-associates every return with its line); default 20;
    * range >= 1. */
  std::size_t max_iterations = 20;
  /** \brief Returns farther than this are not used (sparse, far returns make poor lines) [m]; default 20;
    * range > 0. */
  double max_range = 20.0;
  /** \brief A return farther than this from its line is not used [m]; default 0.1 (a few times what PSM
    * leaves); range > 0. */
  double max_distance = 0.1;
  /** \brief Scale of the Cauchy weight w = 1 / (1 + (r / s)^2) of a return at distance r from its line [m]:
    * people and moved things a few centimetres off the walls weigh little; default 0.01 (about the range
    * noise of a SICK LMS200); range > 0. */
  double loss_scale = 0.01;
  /** \brief Fewest returns with a line, as a share of the scan's valid returns, or the refinement fails
    * [fraction]; default 0.3; range [0, 1]. */
  double min_inliers = 0.3;
  /** \brief A refinement that moves the pose farther than this from its start fails (the start was wrong,
    * not imprecise) [m]; default 0.1; range > 0. */
  double max_correction_translation = 0.1;
  /** \brief The same for the rotation [rad]; default 2 deg; range > 0. */
  double max_correction_rotation = 2.0 * M_PI / 180.0;
  /** \brief Converged when a step moves less than this [m] (and than its rotation counterpart, this over
    * 10 m, in rad); default 5e-4 (1e-4: the same MIT CSAIL errors at 1.5x the refinement time); range > 0. */
  double step_tolerance = 5e-4;
  /** \brief Directions in which the normal equations' eigenvalue is under this share of the largest are
    * degenerate (a corridor along its axis): the pose keeps its start there [fraction]; default 1e-3;
    * range [0, 1). */
  double degeneracy_ratio = 1e-3;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The outcome of a refinement. */
struct Refinement {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< the scan's pose in the map frame (the start when it failed)
  /** \brief Covariance of `pose` [m^2, rad^2]: sigma^2 (J^T W J)^-1, sigma^2 the weighted mean squared
    * distance to the lines (identity when it failed). */
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  bool converged = false;
  std::string message;          ///< why it failed; empty when converged
  std::size_t inliers = 0;      ///< returns with a line within max_distance at the end
  double rms_distance = 0.0;    ///< weighted RMS distance of those to their lines [m]
  std::size_t iterations = 0;
  std::size_t degenerate_directions = 0;  ///< kept at the start (see degeneracy_ratio)
};

/** \brief Point-to-line alignment of a scan's returns (`points`, sensor frame [m], e.g. slam::deskewedPoints())
  * against a LineField: a LocalMap's lines fitted to many scans, or one scan's ScanLines (Censi 2008's PL-ICP
  * metric): iteratively reweighted Gauss-Newton on the distances of the returns to their
  * lines, n^T (R p + t - c), with Cauchy weights, re-associating every iteration. Meant to polish a
  * converged PSM match: it moves the pose by at most max_correction_* and says when it failed (too few
  * returns near a line, a too large correction, no convergence), never returns a non-finite pose.
  */
Refinement refineScan(const LineField& map, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& start,
                      const RefinementConfig& config = RefinementConfig());

/** \brief refineScan() from `start` (PSM's match); where the map leaves a direction degenerate, once more
  * from `prior` (the motion prior, or a pose graph's estimate), which that second result keeps along it when
  * it converges: along a corridor's axis the scans say nothing and PSM's match may have slid (on the
  * simulated loop of test/slam, by up to 29 cm). */
Refinement refineScan(const LineField& map, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& start,
                      const Eigen::Vector3d& prior, const RefinementConfig& config = RefinementConfig());

}  // namespace polarscan
