#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/format_error.h>

namespace polarscan {
namespace io {

/** \brief One relation of Kümmerle et al. (2009): the robot pose at t2 expressed in its frame at t1. */
struct Relation {
  double t1 = 0.0;     ///< ipc timestamp of the reference scan [s]
  double t2 = 0.0;     ///< ipc timestamp of the current scan [s]
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double z = 0.0;      ///< [m] (0 in 2D data sets)
  double roll = 0.0;   ///< [rad]
  double pitch = 0.0;  ///< [rad]
  double yaw = 0.0;    ///< [rad]
  std::size_t line = 0;  ///< 1-based line in its file
};

/** \brief Reads a relation file: one `t1 t2 x y z roll pitch yaw` per line; blank and '#' lines skipped.
  * \throws FormatError "file:line: relation: expected 8 numbers, got ..." on a malformed line, or when the
  *         file cannot be opened or holds no relation. With `skipped` given, a malformed line is not
  *         thrown but its message ("file:line: relation: ...") appended to `skipped`, and reading goes on. */
std::vector<Relation> readRelations(const std::string& path, std::vector<std::string>* skipped = nullptr);

/** \brief Index of the timestamp nearest to t in an ascending sequence, or -1 when none lies within
  * `tolerance` [s] (default 1 ms, range >= 0). */
long findNearestTimestamp(const std::vector<double>& ascending, double t, double tolerance = 1e-3);

/** \brief Index of the record whose timestamp is nearest to t in records sorted by timestamp, or -1 when
  * none lies within `tolerance` [s] (default 1 ms, range >= 0). */
long findNearestRecord(const std::vector<CarmenRecord>& sorted, double t, double tolerance = 1e-3);

}  // namespace io
}  // namespace polarscan
