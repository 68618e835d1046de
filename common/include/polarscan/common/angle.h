#pragma once

#include <cmath>

namespace polarscan {

/** \brief Wraps an angle into (-pi, pi] [rad]. Angles already in range come back bit for bit, and the
  * difference of two wrapped angles takes one addition (no trigonometry: used per beam).
  */
inline double wrapAngle(double angle) {
  if (angle > -M_PI && angle <= M_PI) return angle;
  if (angle > M_PI && angle <= 3.0 * M_PI) return angle - 2.0 * M_PI;  // a difference of two wrapped angles
  if (angle > -3.0 * M_PI && angle <= -M_PI) return angle + 2.0 * M_PI;
  double a = std::remainder(angle, 2.0 * M_PI);  // [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

}  // namespace polarscan
