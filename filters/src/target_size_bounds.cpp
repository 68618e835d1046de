#include <polarscan/filters/target_size_bounds.h>

#include <stdexcept>
#include <string>

namespace polarscan {
namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("Appendix A: ") + name + " = " + std::to_string(value) + " must be > 0");
}

}  // namespace

TargetSizeBounds computeTargetSizeBounds(const ObstacleScenario& s) {
  requirePositive(s.obstacle_diameter, "obstacle diameter R [m]");
  requirePositive(s.max_range, "maximum range D [m]");
  requirePositive(s.resolution, "resolution [rad]");
  if (!(s.robot_size >= 0.0)) throw std::invalid_argument("Appendix A: robot size M [m] must be >= 0");
  if (!(s.safety_distance >= 0.0)) throw std::invalid_argument("Appendix A: safety distance e [m] must be >= 0");
  if (s.beam_count == 0) throw std::invalid_argument("Appendix A: beam count N must be >= 1");
  TargetSizeBounds b;
  b.distance_min = s.robot_size / 2.0 + s.obstacle_diameter / 2.0 + s.safety_distance;  // (A2)
  b.distance_max = s.max_range - s.obstacle_diameter / 2.0;
  if (b.distance_min > b.distance_max)
    throw std::invalid_argument("Appendix A: M/2 + R/2 + e = " + std::to_string(b.distance_min) +
                                " m exceeds D - R/2 = " + std::to_string(b.distance_max) + " m");
  const auto angularSize = [&](double d) { return 2.0 * std::asin(s.obstacle_diameter / (2.0 * d)); };  // (A1)
  b.theta_min = angularSize(b.distance_max);
  b.theta_max = angularSize(b.distance_min);
  const double scan_range = static_cast<double>(s.beam_count) * s.resolution;  // N delta phi of (A4)
  b.c1 = b.theta_min / scan_range;
  b.c2 = b.theta_max / scan_range;
  return b;
}

}  // namespace polarscan
