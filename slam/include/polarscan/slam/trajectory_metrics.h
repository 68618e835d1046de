#pragma once

#include <cstddef>
#include <vector>

#include <polarscan/evaluation/metrics.h>
#include <polarscan/io/relations.h>
#include <polarscan/slam/trajectory.h>

namespace polarscan {
namespace slam {

/** \brief Mean and sample standard deviation of absolute errors (target polarscan::slam_io). */
struct ErrorStatistics {
  std::size_t count = 0;
  double mean_translation = 0.0;  ///< [m]
  double std_translation = 0.0;   ///< [m]
  double mean_rotation = 0.0;     ///< [rad]
  double std_rotation = 0.0;      ///< [rad]
  double max_translation = 0.0;   ///< [m]
};

/** \brief The statistics of a set of errors (zeros for none). */
ErrorStatistics errorStatistics(const std::vector<evaluation::PoseError>& errors);

/** \brief The Kümmerle et al. (2009) relation metric of a trajectory: for every relation whose two times
  * match a pose within `tolerance` [s] (default 1 ms, range >= 0), the error of the estimated relative
  * pose between(p(t1), p(t2)) against the relation. */
struct RelationEvaluation {
  std::vector<evaluation::PoseError> errors;  ///< in the relations' order (found ones only)
  std::vector<std::size_t> relation_index;     ///< the relation of each error (index into `relations`)
  std::size_t missing = 0;                    ///< relations with a time not in the trajectory
  ErrorStatistics statistics;
};
RelationEvaluation evaluateRelations(const Trajectory& trajectory, const std::vector<io::Relation>& relations,
                                     double tolerance = 1e-3);

/** \brief The poses the relations within `max_gap` [s] of each other (default 2, range > 0) imply: a
  * spanning tree of the relations, breadth first from the earliest time (at the origin), each relation's
  * time t2 placed at compose(pose(t1), relation) (or the reverse). Times are sorted; a relation closing a
  * cycle is not used, a time not joined to the earliest one gets no pose. The local relations of MIT CSAIL
  * form one chain over 1045 scans, so this is the trajectory they stand for.
  * \throws std::invalid_argument when no relation lies within max_gap. */
Trajectory chainRelations(const std::vector<io::Relation>& relations, double max_gap = 2.0);

/** \brief Absolute trajectory error: the RMSE (and mean) of the position errors after the rigid 2D alignment
  * (rotation and translation, no scale; Horn/Umeyama) of `estimate` onto `truth` (same count, paired). */
struct AbsoluteTrajectoryError {
  double rmse = 0.0;  ///< [m]
  double mean = 0.0;  ///< [m]
  double max = 0.0;   ///< [m]
  Pose2 alignment = Pose2::Zero();  ///< applied to the estimate [m, m, rad]
};
/** \throws std::invalid_argument when the counts differ or are 0. */
AbsoluteTrajectoryError absoluteTrajectoryError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth);

/** \brief Relative pose error between poses `step` apart (default 1; range >= 1): the errors of
  * between(e_i, e_i+step) against between(g_i, g_i+step). \throws std::invalid_argument on count mismatch. */
ErrorStatistics relativePoseError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth,
                                  std::size_t step = 1);

}  // namespace slam
}  // namespace polarscan
