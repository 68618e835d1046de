#pragma once
// Hand-made scenes at two moments for the moved-return tests: what each beam hit is known exactly.

#include <cmath>
#include <vector>

#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace test {

constexpr double kDeg = M_PI / 180.0;
constexpr double kLegRadius = 0.065;  // a leg of 0.13 m diameter (the simulator's walkers)

/** A 10 m x 8 m room with the sensor near one end: the back wall is 8 m away, the side walls 4 m. */
inline simulation::Scene roomScene() {
  simulation::Scene s;
  s.walls.push_back({{-2.0, -4.0}, {8.0, -4.0}});
  s.walls.push_back({{8.0, -4.0}, {8.0, 4.0}});
  s.walls.push_back({{8.0, 4.0}, {-2.0, 4.0}});
  s.walls.push_back({{-2.0, 4.0}, {-2.0, -4.0}});
  return s;
}

/** Two legs 0.25 m apart (centres), across the line from the origin, centred at `centre`. */
inline void addPerson(simulation::Scene& scene, const Eigen::Vector2d& centre) {
  const Eigen::Vector2d across = Eigen::Vector2d(-centre.y(), centre.x()).normalized();
  scene.discs.push_back({centre + 0.125 * across, kLegRadius});
  scene.discs.push_back({centre - 0.125 * across, kLegRadius});
}

/** The beams of `scan` (seen from `pose`) that hit something of `with` closer than `without` shows by
  * more than `by` [m]: the beams on an added object. */
inline std::vector<std::size_t> beamsOn(const simulation::Scene& with, const simulation::Scene& without,
                                        const simulation::Pose2& pose, const simulation::RangeSensor& sensor,
                                        double by = 1e-6) {
  const PolarScan a = simulation::castScan(with, pose, sensor);
  const PolarScan b = simulation::castScan(without, pose, sensor);
  std::vector<std::size_t> beams;
  for (std::size_t i = 0; i < a.ranges.size(); ++i)
    if (std::isfinite(a.ranges[i]) && !(a.ranges[i] >= b.ranges[i] - by)) beams.push_back(i);
  return beams;
}

}  // namespace test
}  // namespace polarscan
