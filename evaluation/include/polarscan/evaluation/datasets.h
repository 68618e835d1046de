#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <polarscan/evaluation/evaluate.h>
#include <polarscan/io/carmen_log.h>
#include <polarscan/io/keyframes.h>
#include <polarscan/io/relations.h>

namespace polarscan {
namespace evaluation {

/** \brief Which pairs a loader kept and why it dropped the others (for the report). */
struct LoadStats {
  std::size_t candidates = 0;          ///< relations, keyframe pairs or bag scans considered
  std::size_t kept = 0;                ///< pairs returned
  std::size_t too_far_apart = 0;       ///< relations whose scans lie more than max_gap apart
  std::size_t scan_not_found = 0;      ///< relations with a timestamp matching no scan within 1 ms
  std::size_t without_odometry = 0;    ///< keyframe pairs lacking odometry on either side (guess = 0)
};

/** \brief A directory in the simulator's format: DIR/truth.tsv (`id family dx dy dtheta movers`) and
  * DIR/<id>_ref.pcd, DIR/<id>_cur.pcd. Truth = (dx, dy, dtheta), guess = 0 (no odometry), family as given.
  * \throws std::runtime_error (io::FormatError, simulation::TruthTableError) naming the bad file. */
std::vector<EvalPair> loadPairDirectory(const std::string& dir, std::size_t limit = 0);

/** \brief Kümmerle et al.'s relations on a CARMEN log: for each relation (t1, t2) whose scans lie at most
  * `max_gap` [s] apart (default 2, range > 0), the scan at t2 is matched against the scan at t1; the
  * guess is the odometry between them (the scans' odometry poses), the truth the relation.
  * `limit` > 0 keeps only the first `limit` pairs. Ids are "t1-t2" with 6 decimals; family "".
  * \throws io::FormatError naming the file and line. */
std::vector<EvalPair> loadRelationPairs(const std::string& log, const std::string& relations, double max_gap = 2.0,
                                        std::size_t limit = 0, LoadStats* stats = nullptr);

/** \brief relationPairs on records already read (scans sorted by timestamp; see loadRelationPairs). */
std::vector<EvalPair> relationPairs(const std::vector<io::CarmenRecord>& scans,
                                    const std::vector<io::Relation>& relations, double max_gap,
                                    std::size_t limit = 0, LoadStats* stats = nullptr);

/** \brief Consecutive keyframes of a GMapping-corrected log (io::KeyframeReader: FLASER lines are keyframes
  * whose pose is GMapping's corrected pose): truth = the relative corrected pose, guess = the odometry
  * motion since the previous keyframe (io::Keyframe::odometry_delta; the ODOM lines are re-anchored at every
  * keyframe, see io/keyframes.h). A pair with no ODOM line between its keyframes other than GMapping's echo of
  * the first one's pose (all of orebro) gets the guess 0 and counts in LoadStats::without_odometry.
  * Ids are the 0-based index of the current keyframe; family "". `limit` > 0 keeps the first pairs only.
  * \throws io::FormatError naming the file and line. */
std::vector<EvalPair> loadKeyframePairs(const std::string& log, std::size_t limit = 0, LoadStats* stats = nullptr);

/** \brief Keyframe pairs from keyframes already read, in log order (see loadKeyframePairs). */
std::vector<EvalPair> keyframePairs(const std::vector<io::Keyframe>& keyframes, std::size_t limit = 0,
                                    LoadStats* stats = nullptr);

/** \brief A stationary scanner in a ROS 1 bag: every scan of `topic` after the first is matched against
  * the first; guess = truth = 0, so the error is the estimated motion. Ids are the scan index.
  * \throws io::FormatError (bag missing, topic absent) or std::runtime_error when this build cannot
  *         read bags. */
std::vector<EvalPair> loadStationaryBagPairs(const std::string& bag, const std::string& topic, std::size_t limit = 0,
                                             LoadStats* stats = nullptr);

/** \brief The cloud of a CARMEN or bag scan: one point per beam, NaN for no return. */
ScanCloud::Ptr scanCloud(const io::LaserScan& scan);

}  // namespace evaluation
}  // namespace polarscan
