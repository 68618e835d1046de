#pragma once

#include <cmath>
#include <cstddef>

namespace polarscan {

/** \brief The scenario of Appendix A (Figure A1): a robot detecting a moving circular obstacle. */
struct ObstacleScenario {
  /** \brief Robot size M [m]; default 0.38 (Pioneer 3-DX); range >= 0. */
  double robot_size = 0.38;
  /** \brief Maximum detectable range D [m]; default 3.5; range > obstacle_diameter. */
  double max_range = 3.5;
  /** \brief Obstacle diameter R [m]; default 0.15 (a human leg); range > 0. */
  double obstacle_diameter = 0.15;
  /** \brief Safety distance e [m] the obstacle keeps from the robot; default 0.5; range >= 0. */
  double safety_distance = 0.5;
  /** \brief Number of beams N; default 181; range >= 1. */
  std::size_t beam_count = 181;
  /** \brief Angular resolution delta phi [rad]; default 1 deg; range > 0. */
  double resolution = M_PI / 180.0;
};

/** \brief Bounds of Eq. (13) derived from Appendix A. Angles in radians. */
struct TargetSizeBounds {
  double distance_min = 0.0;  ///< d_min = M/2 + R/2 + e [m], lower end of (A2)
  double distance_max = 0.0;  ///< d_max = D - R/2 [m], upper end of (A2)
  double theta_min = 0.0;     ///< 2 asin(R / (2 d_max)) [rad], (A1) at d_max
  double theta_max = 0.0;     ///< 2 asin(R / (2 d_min)) [rad], (A1) at d_min
  double c1 = 0.0;            ///< theta_min / (N delta phi), (A4)
  double c2 = 0.0;            ///< theta_max / (N delta phi), (A4)
};

/** \brief Computes c1, c2 from (A1), (A2) and (A4), consistently.
  *
  * The paper is not self-consistent: its (A3) drops e, and Table A1's theta_min = 6.360 deg (c1 = 0.035)
  * is only reproduced with M in the numerator, 2 asin(0.38 / 6.85). (A1)-(A2) as stated give, for the
  * paper's scenario (the defaults of ObstacleScenario), theta_max = 11.253 deg and c2 = 0.062 (as in
  * Table A1) and theta_min = 2.510 deg, c1 = 0.0139. This function implements (A1)-(A2); the filter
  * keeps the published c1 = 0.035, c2 = 0.062 as defaults because the paper's experiments used them.
  * \throws std::invalid_argument naming the parameter when the scenario is impossible (d_min > d_max,
  *         non-positive R, D or resolution, negative M or e, N = 0).
  */
TargetSizeBounds computeTargetSizeBounds(const ObstacleScenario& scenario);

}  // namespace polarscan
