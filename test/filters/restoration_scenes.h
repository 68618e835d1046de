#pragma once
// Synthetic scans with known static surfaces for the scan restoration tests.

#include <cmath>

#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace test {

constexpr double kDeg = M_PI / 180.0;
constexpr double kLegRadius = 0.065;  // a leg of ~0.13 m diameter

/** A wall along x = wall_x [m] seen from the origin looking along +x. */
inline simulation::Scene wallScene(double wall_x = 4.0) {
  simulation::Scene scene;
  scene.walls.push_back({{wall_x, -6.0}, {wall_x, 6.0}});
  return scene;
}

/** Adds a person (two legs, centres `spread` apart across the line of sight) at `distance` [m] and
  * `bearing` [rad] from the origin. */
inline void addPerson(simulation::Scene& scene, double distance, double bearing, double spread = 0.25) {
  const Eigen::Vector2d centre = distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d across(-std::sin(bearing), std::cos(bearing));
  scene.discs.push_back({centre + 0.5 * spread * across, kLegRadius});
  scene.discs.push_back({centre - 0.5 * spread * across, kLegRadius});
}

/** A door leaf `leaf` [m] long, hinged at (hinge_x, wall_y) on a wall along y = wall_y, swung `opening`
  * [rad] towards the sensor; the doorway behind it is 0.1 m narrower than the leaf, a room wall 3 m
  * behind. The sensor sits at (sensor_x, 0) looking along +y. */
struct DoorScene {
  double wall_y = 6.0;
  double hinge_x = 0.6;
  double leaf = 0.9;
  double opening = 40.0 * kDeg;
  double sensor_x = 0.6;

  simulation::WallSegment doorLeaf() const {
    return {{hinge_x, wall_y}, {hinge_x - leaf * std::cos(opening), wall_y - leaf * std::sin(opening)}};
  }
  simulation::Scene scene() const {
    simulation::Scene s;
    s.walls.push_back({{hinge_x, wall_y}, {8.0, wall_y}});
    s.walls.push_back({{-8.0, wall_y}, {hinge_x - leaf + 0.1, wall_y}});
    s.walls.push_back(doorLeaf());
    s.walls.push_back({{-8.0, wall_y + 3.0}, {8.0, wall_y + 3.0}});
    return s;
  }
  simulation::Pose2 pose() const {
    simulation::Pose2 p;
    p.x = sensor_x;
    p.theta = M_PI / 2.0;
    return p;
  }
};

/** A rectangular room seen from inside, looking along +x at its back wall x = depth [m] from corner to
  * corner; the side walls y = +-half_width [m] run back behind the sensor. */
inline simulation::Scene roomScene(double depth = 4.0, double half_width = 2.0) {
  simulation::Scene scene;
  scene.walls.push_back({{-1.0, -half_width}, {depth, -half_width}});
  scene.walls.push_back({{depth, -half_width}, {depth, half_width}});
  scene.walls.push_back({{depth, half_width}, {-1.0, half_width}});
  return scene;
}

/** A wall along x = wall_x [m] with a recess `width` [m] wide and `depth` [m] deep centred on the x axis. */
inline simulation::Scene recessScene(double wall_x = 3.0, double width = 0.4, double depth = 0.3) {
  simulation::Scene scene;
  const double h = 0.5 * width;
  const double back = wall_x + depth;
  scene.walls.push_back({{wall_x, -6.0}, {wall_x, -h}});
  scene.walls.push_back({{wall_x, -h}, {back, -h}});
  scene.walls.push_back({{back, -h}, {back, h}});
  scene.walls.push_back({{back, h}, {wall_x, h}});
  scene.walls.push_back({{wall_x, h}, {wall_x, 6.0}});
  return scene;
}

/** A regular polygon of `sides` walls, circumradius `radius` [m], around the origin: every turn is
  * 360 / sides deg. */
inline simulation::Scene polygonScene(int sides, double radius) {
  simulation::Scene scene;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides + 0.1;
    const double b = 2.0 * M_PI * (k + 1) / sides + 0.1;
    scene.walls.push_back({radius * Eigen::Vector2d(std::cos(a), std::sin(a)),
                           radius * Eigen::Vector2d(std::cos(b), std::sin(b))});
  }
  return scene;
}

}  // namespace test
}  // namespace polarscan
