#pragma once

#include <fstream>
#include <string>

#include <polarscan/io/format_error.h>
#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace apps {

/** \brief Streams a "ranges text" file: plain laser scans, one per line, sharing one bearing grid.
  *
  * Format (also in `polarscan convert --help`):
  * \code
  * # any line starting with '#' is a comment; blank lines are skipped
  * angle_min angle_increment range_min range_max    <- first data line: [rad] [rad] [m] [m]
  * r_0 r_1 ... r_{N-1}                              <- one scan per line [m], same N on every line
  * \endcode
  * The grid is that of io::LaserScan: beam i at angle_min + i * angle_increment (counter-clockwise from +x),
  * angle_increment > 0, 0 <= range_min < range_max (range_max may be `inf`). A range is a return when it is
  * finite and range_min <= r < range_max; `nan`, `inf` or any value outside that is "no return".
  */
class RangesTextReader {
 public:
  /** \throws io::FormatError naming the file (and line) when it cannot be opened or its header is malformed. */
  explicit RangesTextReader(const std::string& path);

  /** \brief Reads the next scan (timestamp = its 0-based scan number). \return false at the end of the file.
    * \throws io::FormatError "file:line: ..." on a non-numeric field, a line whose beam count differs from
    *         the first scan's, or a first scan whose beams do not fit the header's grid (more than 360 deg,
    *         more than ScanGeometry::kMaxBeamCount beams). */
  bool next(io::LaserScan& scan);

  /** \brief 1-based line number of the last line read. */
  std::size_t lineNumber() const { return line_; }

 private:
  /** \brief The numbers of the next data line into `values`; false at the end of the file. */
  bool nextDataLine(std::vector<double>& values);

  std::string path_;
  std::ifstream in_;
  std::size_t line_ = 0;
  std::size_t scans_ = 0;
  std::size_t beams_ = 0;  ///< beams of every scan, set by the first
  io::LaserScan header_;   ///< the grid and range limits of the header line, no ranges
};

}  // namespace apps
}  // namespace polarscan
