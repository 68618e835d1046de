#pragma once

#include <string>

#include <polarscan/io/carmen_log.h>

namespace polarscan {
namespace io {

/** \brief A keyframe of a GMapping-corrected CARMEN log (../shared/data/radish-corrected).
  *
  * In those logs every FLASER line is a keyframe whose pose fields hold GMapping's corrected pose, and the
  * ODOM lines are the odometry-rate trajectory in the raw odometry frame. The odometry at a keyframe is the
  * last ODOM message before it (same time stamp in these logs). Consecutive keyframes thus give a
  * pseudo-ground-truth relative pose (from `corrected`) and an odometry guess (from `odometry`).
  */
struct Keyframe {
  /** \brief The FLASER record; scan.laser = scan.odom = the corrected pose. */
  CarmenRecord scan;
  /** \brief The corrected pose (= scan.laser) [m, m, rad]. */
  Pose2D corrected;
  /** \brief Pose of the last ODOM message before the keyframe [m, m, rad, odometry frame]. */
  Pose2D odometry;
  /** \brief False when no ODOM message preceded the keyframe (then odometry = corrected). */
  bool has_odometry = false;
};

/** \brief Streams the keyframes of a GMapping-corrected log (plain or gzip), see Keyframe. */
class KeyframeReader {
 public:
  /** \throws FormatError when the file cannot be opened or is empty. */
  explicit KeyframeReader(const std::string& path, const CarmenLogOptions& options = CarmenLogOptions());

  /** \brief Reads the next keyframe. \return false at the end of the log.
    * \throws FormatError on a malformed message. */
  bool next(Keyframe& keyframe);

 private:
  CarmenLogReader reader_;
  CarmenRecord record_;
  Pose2D last_odometry_;
  bool has_odometry_ = false;
};

}  // namespace io
}  // namespace polarscan
