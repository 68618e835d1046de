#pragma once

#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <polarscan/io/format_error.h>
#include <polarscan/io/laser_scan.h>
#include <polarscan/io/saturation.h>

namespace polarscan {
namespace io {

/** \brief A planar pose: position [m] and heading [rad] in the log's world frame. */
struct Pose2D {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad], counter-clockwise from +x
};

/** \brief The CARMEN messages polarscan reads; every other message is skipped. */
enum class CarmenMessage {
  kFlaser,       ///< `FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc host logger`
  kRobotLaser1,  ///< `ROBOTLASER1 type start fov res max acc rem n r1..rn m e1..em laser(3) robot(3) tv rv fwd side turn ipc host logger`
  kOdom,         ///< `ODOM x y theta tv rv accel ipc host logger`, or in GMapping .gfs output `ODOM x y theta timestamp`
  kLaserReading  ///< GMapping .gfs output: `LASER_READING n r1..rn x y theta timestamp` (pose = GMapping's pose)
};

/** \brief The message keyword, e.g. "FLASER". */
const char* toString(CarmenMessage type);

/** \brief One message of a CARMEN log. */
struct CarmenRecord {
  CarmenMessage type = CarmenMessage::kOdom;
  /** \brief 1-based line of the message in its file. */
  std::size_t line = 0;
  /** \brief ipc timestamp [s] (for LASER_READING its only timestamp). */
  double timestamp = 0.0;
  /** \brief logger timestamp [s] (= timestamp for LASER_READING). */
  double logger_timestamp = 0.0;
  /** \brief ipc host name ("" for LASER_READING). */
  std::string host;
  /** \brief Robot pose from odometry: FLASER odom_x.., ROBOTLASER1 robot pose, ODOM pose, LASER_READING pose. */
  Pose2D odom;
  /** \brief Pose of the laser: FLASER x y theta, ROBOTLASER1 laser pose; = odom for ODOM and LASER_READING.
    * In GMapping-corrected logs FLASER lines are keyframes and this is the corrected pose. */
  Pose2D laser;
  /** \brief The scan (empty ranges for ODOM); no-return readings are NaN, timestamp = this->timestamp. */
  LaserScan scan;

  /** \brief True for messages that carry a scan. */
  bool hasScan() const { return type != CarmenMessage::kOdom; }
};

/** \brief How CARMEN laser readings are interpreted. */
struct CarmenLogOptions {
  /** \brief Readings equal to one of these (within 0.5 mm) are "no return" [m]: the scanners' maximum
    * codes 81.91, 51.16, 51.25, 51.1, 50.0, 32.767 (see ../shared/data/README.md). A log may saturate at
    * another value; `saturation` finds it. */
  std::vector<float> no_return_values{81.91f, 51.16f, 51.25f, 51.1f, 50.0f, 32.767f};
  /** \brief Readings at or above this are no return [m]; default +inf (none), range > 0. Also the
    * range_max of the records' LaserScan. A CarmenLogReader lowers it to the log's saturation value. */
  float max_range = std::numeric_limits<float>::infinity();
  /** \brief Readings below this are no return [m]; default 0, range >= 0. Readings <= 0 never are returns. */
  float min_range = 0.0f;
  /** \brief How a CarmenLogReader finds the reading the log's scanner saturates at (detectSaturation);
    * `saturation.enabled = false` keeps only the codes above. parseCarmenLine does not use it (one line
    * cannot show a log's saturation). */
  SaturationDetection saturation;
};

/** \brief Bearing grid of an n-beam FLASER/LASER_READING scan by the CARMEN convention: 180 deg, first
  * beam at -90 deg; n even (180, 360): step 180/n deg; n odd (181, 361): step 180/(n-1) deg.
  * \throws ScanModelError for n < 2. */
ScanGeometry flaserGeometry(std::size_t beams);

/** \brief Streams the messages of a CARMEN log (plain text or gzip, detected from the content) one line
  * at a time; never loads the whole file.
  *
  * Unless options.saturation.enabled is false, the constructor first finds the log's saturation value
  * (detectSaturation, one pass over the file in bounded memory) and readings at or above it are no return
  * (saturation() says what was found).
  *
  * \code
  * polarscan::io::CarmenLogReader reader("mit.clf");
  * polarscan::io::CarmenRecord r;
  * while (reader.next(r)) if (r.hasScan()) use(r.scan, r.laser);
  * \endcode
  */
class CarmenLogReader {
 public:
  /** \throws FormatError when the file cannot be opened or is empty. */
  explicit CarmenLogReader(const std::string& path, const CarmenLogOptions& options = CarmenLogOptions());
  ~CarmenLogReader();
  CarmenLogReader(CarmenLogReader&&) noexcept;
  CarmenLogReader& operator=(CarmenLogReader&&) noexcept;

  /** \brief Reads the next FLASER, ROBOTLASER1, ODOM or LASER_READING message into `record`.
    * \return false at the end of the file.
    * \throws FormatError "file:line: MESSAGE: expected ..., got ..." on a malformed message; the line is
    *         consumed, so the next call goes on with the following line (a caller may skip bad lines).
    *         A read error (truncated or corrupt gzip data) is thrown once; later calls return false. */
  bool next(CarmenRecord& record);

  /** \brief What the first pass found the log to saturate at (source kNone when detection is disabled). */
  const Saturation& saturation() const;
  /** \brief The file as given. */
  const std::string& path() const;
  /** \brief Number of lines read so far. */
  std::size_t lineNumber() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/** \brief The reading a CARMEN log's scanner writes when it sees nothing in range, found from the whole log
  * (SaturationDetection): every reading of its FLASER, ROBOTLASER1 and LASER_READING messages as written
  * (no code mapped; ROBOTLASER1 readings at or above their message's maximum_range left out) goes into a
  * SaturationHistogram, and `PARAM robot_front_laser_max` lines into its stated maximum. The pass reads
  * the whole file and keeps only the histogram, so its memory does not grow with the log; malformed lines
  * and read errors are left to the reader to report.
  * \throws FormatError when the file cannot be opened or is empty;
  * \throws std::invalid_argument for a parameter out of its range. */
Saturation detectSaturation(const std::string& path, const SaturationDetection& detection = SaturationDetection());

/** \brief Parses one line of a CARMEN log. \return false for comments, blank lines and other messages.
  * \param file, line name the line in the error message.
  * \throws FormatError on a malformed FLASER, ROBOTLASER1, ODOM or LASER_READING line. */
bool parseCarmenLine(const std::string& text, CarmenRecord& record, const CarmenLogOptions& options = CarmenLogOptions(),
                     const std::string& file = "<string>", std::size_t line = 0);

/** \brief Writes `record` as one FLASER line: ranges in the shortest form that reads back to the same
  * float, poses and timestamps with 6 decimals; no-return beams are written as `no_return` [m], default 81.91.
  * \throws ScanModelError when the scan's grid is not the FLASER convention's for its beam count. */
void writeFlaserLine(std::ostream& out, const CarmenRecord& record, float no_return = 81.91f);

}  // namespace io
}  // namespace polarscan
