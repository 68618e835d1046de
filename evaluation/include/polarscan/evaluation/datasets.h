#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <polarscan/evaluation/evaluate.h>
#include <polarscan/io/carmen_log.h>
#include <polarscan/io/keyframes.h>
#include <polarscan/io/relations.h>

namespace polarscan {
namespace evaluation {

/** \brief An input a loader could not read and skipped: a pair, relation or scan. */
struct SkippedInput {
  std::string item;    ///< what was skipped: the pair id, "relation", "scan" or "pair t1-t2"
  std::string reason;  ///< the error, naming the file and line ("file:line: ...")
};

/** \brief Which pairs a loader kept and why it dropped the others (for the report). */
struct LoadStats {
  std::size_t candidates = 0;          ///< relations, keyframe pairs or bag scans considered
  std::size_t kept = 0;                ///< pairs returned
  std::size_t too_far_apart = 0;       ///< relations whose scans lie more than max_gap apart
  std::size_t scan_not_found = 0;      ///< relations with a timestamp matching no scan within 1 ms
  std::size_t without_odometry = 0;    ///< keyframe pairs lacking odometry on either side (guess = 0)
  /** \brief Pairs, relations and scans that could not be read, in file order. A loader given a LoadStats
    * skips them and goes on; without one it throws the first error instead. */
  std::vector<SkippedInput> skipped;
  /** \brief What the CARMEN log was found to saturate at (io::CarmenLogReader::saturation), set by
    * loadRelationPairs and loadKeyframePairs; absent for the other loaders. */
  std::optional<io::Saturation> saturation;
};

/** \brief A directory in the simulator's format: DIR/truth.tsv (`id family dx dy dtheta movers`) and
  * DIR/<id>_ref.pcd, DIR/<id>_cur.pcd. Truth = (dx, dy, dtheta), guess = 0 (no odometry), family as given.
  * A pair whose PCD files cannot be read is skipped into `stats->skipped` (id, reason) when `stats` is given.
  * \throws std::runtime_error (io::FormatError, simulation::TruthTableError) naming the bad file: the truth
  *         table always, a pair's file only without `stats`. */
std::vector<EvalPair> loadPairDirectory(const std::string& dir, std::size_t limit = 0, LoadStats* stats = nullptr);

/** \brief Kümmerle et al.'s relations on a CARMEN log: for each relation (t1, t2) whose scans lie at most
  * `max_gap` [s] apart (default 2, range > 0), the scan at t2 is matched against the scan at t1; the
  * guess is the odometry between them (the scans' odometry poses), the truth the relation.
  * `limit` > 0 keeps only the first `limit` pairs. Ids are "t1-t2" with 6 decimals; family "".
  * With `stats` given, malformed log lines (scans), malformed relation lines and pairs whose scan does
  * not fit the scan model are skipped into stats->skipped.
  * \throws io::FormatError naming the file and line (the first bad line without `stats`; a log or relation
  *         file that cannot be opened, or holds no relation, always). */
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
  * With `stats` given, a malformed line is skipped into stats->skipped (the pair then spans it).
  * \throws io::FormatError naming the file and line (without `stats`, or when the log cannot be opened). */
std::vector<EvalPair> loadKeyframePairs(const std::string& log, std::size_t limit = 0, LoadStats* stats = nullptr);

/** \brief Keyframe pairs from keyframes already read, in log order (see loadKeyframePairs). */
std::vector<EvalPair> keyframePairs(const std::vector<io::Keyframe>& keyframes, std::size_t limit = 0,
                                    LoadStats* stats = nullptr);

/** \brief A stationary scanner in a ROS 1 bag: every scan of `topic` after the first is matched against
  * the first; guess = truth = 0, so the error is the estimated motion. Ids are the scan index. With `stats`
  * given, a message that cannot be read or a scan off the scan model is skipped into stats->skipped.
  * \throws io::FormatError (bag missing, topic absent) or std::runtime_error when this build cannot
  *         read bags. */
std::vector<EvalPair> loadStationaryBagPairs(const std::string& bag, const std::string& topic, std::size_t limit = 0,
                                             LoadStats* stats = nullptr);

/** \brief The cloud of a CARMEN or bag scan: one point per beam, NaN for no return. */
ScanCloud::Ptr scanCloud(const io::LaserScan& scan);

}  // namespace evaluation
}  // namespace polarscan
