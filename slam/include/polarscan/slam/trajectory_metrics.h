#pragma once

#include <cstddef>
#include <string>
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
  * pose between(p(t1), p(t2)) against the relation. Relations are keyed by time: evaluateRelations()
  * throws std::invalid_argument when the trajectory's times repeat or go back (checkTimestamps()). */
struct RelationEvaluation {
  std::vector<evaluation::PoseError> errors;  ///< in the relations' order (found ones only)
  std::vector<std::size_t> relation_index;     ///< the relation of each error (index into `relations`)
  std::size_t missing = 0;                    ///< relations with a time not in the trajectory
  ErrorStatistics statistics;
};
RelationEvaluation evaluateRelations(const Trajectory& trajectory, const std::vector<io::Relation>& relations,
                                     double tolerance = 1e-3);

/** \brief How the poses of a trajectory are paired with the scans of a log (associateScans()). */
enum class ScanAssociation {
  kTime,       ///< nearest time: both the trajectory's and the log's times strictly increase
  kScanIndex,  ///< the trajectory's scan index column (Trajectory::scans)
  kLineOrder   ///< line i is scan i: a file without that column that holds one pose per scan
};

/** \brief The pose of each scan of a log in a trajectory. */
struct ScanPoses {
  ScanAssociation by = ScanAssociation::kTime;
  /** \brief For each scan of the log, the index of its pose in the trajectory, or -1 where it has none. */
  std::vector<long> pose;
  /** \brief How and why, for the user: "by time", or e.g. "by scan index (the log's timestamps: ...)". */
  std::string reason;
};

/** \brief Pairs the poses of `trajectory` with the scans of a log whose timestamps are `log_times` (in scan
  * order): by time, nearest within `tolerance` [s] (default 1 ms, range >= 0), where the trajectory's and
  * the log's times both strictly increase; else by the trajectory's scan index; else, for a file without
  * that column, by line order when it holds one pose per scan of the log.
  * \throws std::invalid_argument when neither time nor a scan index column applies and the counts differ,
  *         or a scan index lies beyond the log's scans. */
ScanPoses associateScans(const Trajectory& trajectory, const std::vector<double>& log_times, double tolerance = 1e-3);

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
