#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/correlative/correlative_scan_matcher.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief Bounds of a search window's half-widths (the wide basin's, a loop closure search's). */
struct WindowBounds {
  double min_translation = 0.0;  ///< [m]; range 0 <= min <= max, finite
  double max_translation = 1.0;  ///< [m]
  double min_rotation = 0.0;     ///< [rad]; range 0 <= min <= max, finite
  double max_rotation = 1.0;     ///< [rad]

  /** \brief Throws std::invalid_argument "<stage> min_window_translation = ..." for bounds out of range. */
  void validate(const char* stage) const;
};

/** \brief Parameters of the odometry's wide-basin stage: a correlative search (Olson 2009) of each scan
  * against a grid of the last keyframes, around the motion prior, in a window sized by the prior's
  * uncertainty; PSM then starts from its pose (Hess et al. 2016, Section IV: scan-to-submap matching). */
struct WideBasinConfig {
  /** \brief Run the stage; default true (false: PSM starts from the motion prior). */
  bool enabled = true;
  /** \brief The correlative matcher (grid 5 cm, sigma 5 cm, depth 5; a small pull towards the prior so that
    * of poses a corridor cannot tell apart the prior's wins). */
  CorrelativeMatcherConfig matcher = defaultMatcher();
  /** \brief Keyframes in the grid, the current one and those before it [keyframes]; default 10; range >= 1. */
  std::size_t keyframes = 10;
  /** \brief Half-width of the window in standard deviations of the prior's uncertainty since the previous
    * scan [sigma]; default 3; range >= 0. */
  double sigma_count = 3.0;
  /** \brief Bounds of the window's half-width: translation 0.3 to 1.0 m (the minimum covers odometry worse
    * than its noise model), rotation 10 to 45 deg (wheel odometry that turns 30 deg wrong in a keyframe step:
    * the Radish csail log). */
  WindowBounds window{0.3, 1.0, 10.0 * M_PI / 180.0, 45.0 * M_PI / 180.0};
  /** \brief A match within agreement_translation [m] and agreement_rotation [rad] of the wide basin's pose,
    * whose score beats the score of the motion prior by more than vote_margin [fraction], has the map's vote:
    * the odometry and constant velocity do not outvote it (OdometryConfig::match_outlier_gate). Where the prior
    * lays the scan on the map nearly as well (a crowd walking with the robot says "no motion", the walls
    * say the odometry is right), the priors still outvote it; defaults 0.15 m (three cells), 3 deg, 0.3;
    * ranges >= 0. */
  double agreement_translation = 0.15;
  double agreement_rotation = 3.0 * M_PI / 180.0;
  double vote_margin = 0.3;
  /** \brief A converged match that the wheel odometry disputes (outside OdometryConfig::odometry_gate under the
    * odometry's scaled noise) stands only where its score on the map beats the odometry pose's by more than
    * this; otherwise the odometry stands (a match 6 deg off on a straight corridor, 77 deg off in a turn: the
    * Radish infinite-corridor and fhw logs) [fraction]; default 0.05; range >= 0; inf: the odometry always
    * wins a dispute (0.03 and 0.05 leave MIT CSAIL at 2.62 cm, 0.1 costs it 0.03 cm, 0.2 0.24 cm). */
  double dispute_margin = 0.05;
  /** \brief A scan without odometry whose match failed from every prior is searched once more around standing
    * still, over +-lost_window_translation [m] and +-lost_window_rotation [rad], before the prior stands (the
    * Radish orebro log: no odometry, keyframes up to 3 m and 0.75 rad apart); defaults 3 m and 60 deg; ranges
    * > 0 (1 m / 45 deg: orebro 10.2 m ATE, 3 m / 60 deg: 7.6 m). */
  double lost_window_translation = 3.0;
  double lost_window_rotation = 60.0 * M_PI / 180.0;
  /** \brief Where PSM fails from every prior, the map places the scan instead of leaving it at the prior: it is
    * refined against the local map (OdometryConfig::refinement) from the wide basin's pose (around the
    * odometry's prior; without odometry, the best-scoring of every prior's window and the lost-track window),
    * and where the log has odometry and that refinement fails, the basin's pose stands when it scores at least
    * fallback_min_score, with the standard deviations fallback_sigma_*. The odometry and constant velocity can
    * outvote a placement and the odometry dispute it, as a match. Without odometry nothing could, so a pose the
    * basin found is placed only where the refinement confirms it: basin poses alone, around constant velocity,
    * found a turn 78 deg the wrong way on the Radish fhw log and took orebro (no odometry) from 8.35 to 12.2 m;
    * refined placements took orebro to 6.19 m (a spin on the spot, then a corridor where PSM finds the
    * translation unobservable and constant velocity went on spinning 42 deg per keyframe).
    * Without the placement a failed match left the odometry's error in the trajectory: on the outdoor Radish
    * freiburg-campus log, 39 of the 47 keyframe steps more than 4 deg off were failed matches (too few
    * returns seen by both scans, turns on the spot where the wheels slip 5 deg per step); docs/slam.md;
    * default true. */
  bool map_fallback = true;
  /** \brief The basin's score at which its pose stands alone [fraction]; default 0.5; range [0, 1]. */
  double fallback_min_score = 0.5;
  /** \brief The standard deviations of a pose the basin placed alone [m], [rad]: a few of its 5 cm cells and
    * angular steps; defaults 0.1 m and 1 deg; ranges > 0. */
  double fallback_sigma_translation = 0.1;
  double fallback_sigma_rotation = 1.0 * M_PI / 180.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
  /** \brief The matcher's defaults for this stage. */
  static CorrelativeMatcherConfig defaultMatcher();
};

/** \brief The half-widths `sigma_count` standard deviations of `covariance` span, clamped to `bounds`. */
SearchWindow searchWindow(const Eigen::Matrix3d& covariance, double sigma_count, const WindowBounds& bounds);

}  // namespace slam
}  // namespace polarscan
