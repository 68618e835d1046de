#pragma once

#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief When the beams of a scan are measured: a scanner sweeps its beams in order within
  * `sweep_duration`, and an interlaced one (a SICK LMS200 at 0.5 deg: two 1 deg sweeps offset by
  * 0.5 deg) measures the odd beams `interlace_delay` after the even ones. */
struct ScanTiming {
  /** \brief Time from the first to the last beam of one sweep [s]; default 0 (all beams at once); range
    * >= 0 (LMS200: 180 of the mirror's 360 deg at 75 Hz, 6.67 ms). */
  double sweep_duration = 0.0;
  /** \brief Delay of the odd beams after the even ones [s]; default 0 (not interlaced); range >= 0
    * (LMS200 at 0.5 deg: one mirror turn, 13.3 ms; MIT CSAIL's odd beams align to the even ones at
    * 13.4 ms times the turn rate, docs/slam.md). */
  double interlace_delay = 0.0;

  /** \brief Time of beam i of a scan of `beams` beams relative to the scan's middle [s]. */
  double beamTime(std::size_t i, std::size_t beams) const;
  /** \brief True when every beam is measured at once (no deskewing). */
  bool instantaneous() const { return sweep_duration == 0.0 && interlace_delay == 0.0; }
  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The finite returns of `scan` with range <= max_range as points in the sensor frame at the scan's
  * middle [m]: each return moved by the sensor's motion between its beam's time and the middle, for a
  * constant `velocity` (vx [m/s], vy [m/s], omega [rad/s], sensor frame). Instantaneous timing or zero
  * velocity gives the plain polar-to-Cartesian points. */
std::vector<Eigen::Vector2d> deskewedPoints(const PolarScan& scan, const Pose2& velocity, const ScanTiming& timing,
                                            double max_range);

}  // namespace slam
}  // namespace polarscan
