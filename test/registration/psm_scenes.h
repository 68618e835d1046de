#pragma once

// Ray-cast test scenes and helpers shared by the registration tests.

#include <cmath>
#include <random>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace test {

using simulation::Disc;
using simulation::Pose2;
using simulation::Scene;
using simulation::WallSegment;

inline double deg(double d) { return d * M_PI / 180.0; }

/** \brief Closed polygon of walls through `corners`. */
inline void addPolygon(Scene& scene, std::initializer_list<Eigen::Vector2d> corners) {
  std::vector<Eigen::Vector2d> c(corners);
  for (std::size_t i = 0; i < c.size(); ++i) scene.walls.push_back({c[i], c[(i + 1) % c.size()]});
}

/** \brief An 8 m x 6 m room with a pillar, a cabinet and a door niche (nothing symmetric). */
inline Scene room() {
  Scene s;
  addPolygon(s, {{-3, -2.5}, {1.0, -2.5}, {1.0, -3.2}, {2.0, -3.2}, {2.0, -2.5}, {5, -2.5}, {5, 3.5}, {-3, 3.5}});
  addPolygon(s, {{3.2, 1.8}, {4.4, 1.8}, {4.4, 2.6}, {3.2, 2.6}});
  s.discs.push_back({{-1.5, 2.0}, 0.25});
  return s;
}

/** \brief A 2 m wide corridor along x from x = -5 to x = 6 with end walls. */
inline Scene corridorWithEnds() {
  Scene s;
  addPolygon(s, {{-5, -1}, {6, -1}, {6, 1}, {-5, 1}});
  return s;
}

/** \brief A 2 m wide corridor along x, 200 m long: no end within range. */
inline Scene featurelessCorridor() {
  Scene s;
  s.walls.push_back({{-100, -1}, {100, -1}});
  s.walls.push_back({{-100, 1}, {100, 1}});
  return s;
}

/** \brief An L-junction: a corridor along x ending in a wall at x = 4, a side corridor along +y at x in [2, 4]. */
inline Scene lJunction() {
  Scene s;
  s.walls.push_back({{-6, -1}, {4, -1}});
  s.walls.push_back({{4, -1}, {4, 8}});
  s.walls.push_back({{-6, 1}, {2, 1}});
  s.walls.push_back({{2, 1}, {2, 8}});
  return s;
}

/** \brief A scan cloud (one point per beam, NaN for no return) of `scene` from `pose`. */
inline pcl::PointCloud<pcl::PointXYZ>::Ptr scanCloud(const Scene& scene, const Pose2& pose,
                                                     const simulation::RangeSensor& sensor, std::mt19937* rng = nullptr) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  fromPolarScan(simulation::castScan(scene, pose, sensor, rng), *cloud);
  return cloud;
}

/** \brief The planar transformation of a pose (rotation about z, translation x, y). */
inline Eigen::Matrix4f poseMatrix(const Pose2& p) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = static_cast<float>(std::cos(p.theta));
  m(0, 1) = static_cast<float>(-std::sin(p.theta));
  m(1, 0) = static_cast<float>(std::sin(p.theta));
  m(1, 1) = static_cast<float>(std::cos(p.theta));
  m(0, 3) = static_cast<float>(p.x);
  m(1, 3) = static_cast<float>(p.y);
  return m;
}

/** \brief The pose of a planar transformation. */
inline Pose2 matrixPose(const Eigen::Matrix4f& m) {
  return {m(0, 3), m(1, 3), std::atan2(static_cast<double>(m(1, 0)), static_cast<double>(m(0, 0)))};
}

inline double angleDiff(double a, double b) { return std::atan2(std::sin(a - b), std::cos(a - b)); }

}  // namespace test
}  // namespace polarscan
