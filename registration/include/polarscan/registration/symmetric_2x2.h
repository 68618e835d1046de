#pragma once

#include <algorithm>
#include <cmath>

namespace polarscan {

/** \brief Smallest / largest eigenvalue of the symmetric positive semi-definite matrix [a b; b c]
  * (0 for the zero matrix).
  */
inline double eigenvalueRatio(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  const double largest = mean + radius;
  return largest > 0.0 ? std::max(0.0, mean - radius) / largest : 0.0;
}

}  // namespace polarscan
