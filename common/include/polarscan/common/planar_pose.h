#pragma once

#include <cmath>

#include <Eigen/Core>

namespace polarscan {

/** \brief The 4x4 transformation of a planar pose (x [m], y [m], theta [rad]): rotation theta about z,
  * translation (x, y, 0). The form of pcl::Registration's guess and final transformation.
  */
inline Eigen::Matrix4f planarTransform(const Eigen::Vector3d& pose) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  const float c = static_cast<float>(std::cos(pose.z())), s = static_cast<float>(std::sin(pose.z()));
  m(0, 0) = c;
  m(0, 1) = -s;
  m(1, 0) = s;
  m(1, 1) = c;
  m(0, 3) = static_cast<float>(pose.x());
  m(1, 3) = static_cast<float>(pose.y());
  return m;
}

/** \brief The planar pose (x, y, theta in (-pi, pi]) of a transformation: its translation x, y and the
  * heading of its x axis; z, roll and pitch are ignored.
  */
inline Eigen::Vector3d planarPose(const Eigen::Matrix4f& m) {
  return Eigen::Vector3d(m(0, 3), m(1, 3), std::atan2(static_cast<double>(m(1, 0)), static_cast<double>(m(0, 0))));
}

/** \brief The inverse of a planar pose: if `pose` is frame B in frame A, the result is frame A in frame B. */
inline Eigen::Vector3d inversePlanarPose(const Eigen::Vector3d& pose) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return Eigen::Vector3d(-c * pose.x() - s * pose.y(), s * pose.x() - c * pose.y(), -pose.z());
}

}  // namespace polarscan
