#pragma once

#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <polarscan/simulation/dynamic_scene.h>
#include <polarscan/simulation/scene_family.h>

namespace polarscan {
namespace simulation {

/** \brief An axis-aligned rectangle [m, world frame]. */
struct Rect {
  double x0, y0, x1, y1;
  bool contains(const Eigen::Vector2d& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
  double area() const { return (x1 - x0) * (y1 - y0); }
};

/** \brief The static geometry of one scene plus where the robot and walkers may go and look. */
struct IndoorLayout {
  DynamicScene scene;                        ///< walls, pillars and doors; no walkers yet
  std::vector<Rect> free_space;              ///< union of walkable rectangles
  std::vector<Rect> solids;                  ///< furniture and square pillars: never free
  std::vector<Rect> robot_space;             ///< part of free_space the robot starts in (empty: all of it)
  std::vector<Eigen::Vector2d> look_targets; ///< the robot faces one of them (none: any heading)
  double look_spread = 0.0;                  ///< heading deviation from the target [rad]
  double look_min_distance = 0.0;                                     ///< robot-to-target distance [m]
  double look_max_distance = std::numeric_limits<double>::infinity();  ///< robot-to-target distance [m]
  std::vector<Eigen::Vector2d> must_see;     ///< points in the field of view at both scans (a door)
  std::vector<double> walk_axes;             ///< walkers walk along one of them (none: any direction) [rad]
};

/** \brief Random but plausible geometry of `layout` (not kStatic); its door moves when `moving_door`. */
IndoorLayout buildLayout(SceneFamily layout, bool moving_door, std::mt19937& rng);

}  // namespace simulation
}  // namespace polarscan
