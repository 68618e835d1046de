#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace polarscan {
namespace slam {

/** \brief True when a scan at `current` [s] may be timed against the scan before it at `previous` [s]: both
  * finite and `current` strictly later. The rule of checkTimestamps() and of KeyframeOdometry's switch to
  * scan order. */
inline bool timestampFollows(double previous, double current) {
  return std::isfinite(previous) && std::isfinite(current) && current > previous;
}

/** \brief What the timestamps of a scan sequence are worth (issue 17): some logs print them with 6
  * significant digits (`1.13486e+09`), so that hundreds of scans share one, and others step back. Time
  * differences of such a sequence mean nothing: scan order is the only key left. */
struct TimestampCheck {
  std::size_t scans = 0;       ///< timestamps checked
  std::size_t repeated = 0;    ///< scans whose timestamp equals the previous scan's
  std::size_t decreasing = 0;  ///< scans whose timestamp is before the previous scan's
  std::size_t non_finite = 0;  ///< scans whose timestamp is NaN or infinite
  std::size_t distinct = 0;    ///< distinct finite timestamps
  std::size_t first_bad = 0;   ///< index of the first scan that does not follow the one before it (usable(): 0)

  /** \brief Every timestamp follows the one before it (timestampFollows()): time differences can be used. */
  bool usable() const { return repeated == 0 && decreasing == 0 && non_finite == 0; }
  /** \brief One line for the user, e.g. "timestamps: 394 of 395 scans repeat the previous scan's time, 0 go
    * back, 1 distinct, the first at scan 1"; "timestamps: 395 scans, strictly increasing" when usable(). */
  std::string describe() const;
};

/** \brief Checks a sequence of timestamps [s] in scan order. */
TimestampCheck checkTimestamps(const std::vector<double>& times);

}  // namespace slam
}  // namespace polarscan
