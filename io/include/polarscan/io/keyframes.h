#pragma once

#include <string>

#include <polarscan/io/carmen_log.h>

namespace polarscan {
namespace io {

/** \brief A keyframe of a GMapping-corrected CARMEN log (../shared/data/radish-corrected).
  *
  * In those logs every FLASER line is a keyframe whose pose fields hold GMapping's corrected pose. The ODOM
  * lines are the odometry-rate trajectory, but re-anchored at every keyframe: an ODOM line echoing the
  * corrected pose follows each FLASER line and the next ones integrate odometry from there (checked on the
  * eight logs: the first ODOM after a keyframe lies one odometry step from the corrected pose, not from the
  * last ODOM before it). So the odometry motion between keyframes a and b is the last ODOM pose before b
  * seen from a's corrected pose (`odometry_delta`), and the pseudo ground truth is b's corrected pose seen
  * from a's. Relating ODOM poses of two different keyframes would mix two anchors and leak the correction.
  */
struct Keyframe {
  /** \brief The FLASER record; scan.laser = scan.odom = the corrected pose. */
  CarmenRecord scan;
  /** \brief The corrected pose (= scan.laser) [m, m, rad]. */
  Pose2D corrected;
  /** \brief Pose of the last ODOM message before the keyframe (the previous keyframe's corrected pose plus
    * the odometry since) [m, m, rad]. */
  Pose2D odometry;
  /** \brief False when no ODOM message preceded the keyframe (then odometry = corrected). */
  bool has_odometry = false;
  /** \brief Odometry motion since the previous keyframe, in its corrected frame: the guess for matching this
    * keyframe against the previous one [m, m, rad]; zero for the first keyframe and while no ODOM was read. */
  Pose2D odometry_delta;
};

/** \brief Streams the keyframes of a GMapping-corrected log (plain or gzip), see Keyframe; readings at the
  * log's saturation value are no return, as in CarmenLogReader. */
class KeyframeReader {
 public:
  /** \throws FormatError when the file cannot be opened or is empty. */
  explicit KeyframeReader(const std::string& path, const CarmenLogOptions& options = CarmenLogOptions());

  /** \brief Reads the next keyframe. \return false at the end of the log.
    * \throws FormatError on a malformed message. */
  bool next(Keyframe& keyframe);

  /** \brief The saturation value found for the log (CarmenLogReader::saturation). */
  const Saturation& saturation() const { return reader_.saturation(); }

 private:
  CarmenLogReader reader_;
  CarmenRecord record_;
  Pose2D last_odometry_;
  bool has_odometry_ = false;
  Pose2D previous_corrected_;
  bool has_previous_ = false;
};

}  // namespace io
}  // namespace polarscan
