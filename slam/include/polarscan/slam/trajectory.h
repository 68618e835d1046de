#pragma once

#include <string>
#include <vector>

#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief A timed planar trajectory: pose i at times[i] (target polarscan::slam_io). */
struct Trajectory {
  std::vector<double> times;  ///< [s], ascending
  std::vector<Pose2> poses;   ///< [m, m, rad]
};

/** \brief Writes `t x y theta` per pose (a '#' header line first), 9 decimals.
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeTrajectoryTsv(const std::string& path, const Trajectory& trajectory);

/** \brief Writes the TUM format (`timestamp tx ty tz qx qy qz qw`, z = 0, rotation about z), as evo reads it.
  * \throws std::runtime_error naming `path` when it cannot be written. */
void writeTrajectoryTum(const std::string& path, const Trajectory& trajectory);

/** \brief Reads a file of writeTrajectoryTsv (blank and '#' lines skipped; whitespace separated).
  * \throws io::FormatError "file:line: trajectory: ..." on a malformed line, a non-finite value, times
  *         that go back, or a file that cannot be opened or holds no pose. */
Trajectory readTrajectoryTsv(const std::string& path);

}  // namespace slam
}  // namespace polarscan
