#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief A planar trajectory: pose i at times[i], of scan scans[i] of its log (target polarscan::slam_io). */
struct Trajectory {
  std::vector<double> times;  ///< [s], as the log has them: they may repeat or go back (checkTimestamps())
  std::vector<Pose2> poses;   ///< [m, m, rad]
  /** \brief The 0-based index of each pose's scan in its log, one per pose, strictly increasing; or empty:
    * not known (a file without the column, written before issue 17), and scan(i) is the line order. */
  std::vector<std::size_t> scans;

  /** \brief scans[i], or i where `scans` is empty. */
  std::size_t scan(std::size_t i) const { return scans.empty() ? i : scans[i]; }
};

/** \brief Writes `t x y theta scan` per pose (a '#' header line first; t with 6 decimals, the pose with 9,
  * scan = Trajectory::scan(i)). The times are written as they are, repeated or not.
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeTrajectoryTsv(const std::string& path, const Trajectory& trajectory);

/** \brief Writes the TUM format (`timestamp tx ty tz qx qy qz qw`, z = 0, rotation about z), as evo reads it.
  * TUM needs strictly increasing timestamps: where the trajectory's times are not (checkTimestamps()), the
  * timestamp is the scan index (Trajectory::scan(i), in s) and the header line says so.
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeTrajectoryTum(const std::string& path, const Trajectory& trajectory);

/** \brief Reads a file of writeTrajectoryTsv: `t x y theta scan`, or `t x y theta` (files before issue 17:
  * `scans` stays empty); blank and '#' lines skipped; whitespace separated; every line with the same columns.
  * Times may repeat or go back (never refused: a log's own times do), scan indices must increase.
  * \throws io::FormatError "file:line: trajectory: ..." on a malformed line, a non-finite value, a scan index
  *         that is not a whole number or does not follow the previous line's, or a file that cannot be
  *         opened or holds no pose. */
Trajectory readTrajectoryTsv(const std::string& path);

}  // namespace slam
}  // namespace polarscan
