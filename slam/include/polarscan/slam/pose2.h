#pragma once

#include <cmath>

#include <Eigen/Core>

#include <polarscan/common/angle.h>
#include <polarscan/common/planar_pose.h>

namespace polarscan {
namespace slam {

/** \brief A planar pose (x [m], y [m], theta [rad]): frame B in frame A, p_A = R(theta) p_B + t. */
using Pose2 = Eigen::Vector3d;

/** \brief a (+) b: frame C in A from B in A (`a`) and C in B (`b`); theta wrapped to (-pi, pi]. */
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return Pose2(a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(), wrapAngle(a.z() + b.z()));
}

/** \brief a (-) b: frame B seen from frame A, both given in a common frame (the relative pose a^-1 b). */
inline Pose2 between(const Pose2& a, const Pose2& b) { return compose(inversePlanarPose(a), b); }

/** \brief The covariance of compose(a, b) from those of a and b (first order, a and b independent). */
inline Eigen::Matrix3d composeCovariance(const Pose2& a, const Eigen::Matrix3d& cov_a, const Pose2& b,
                                         const Eigen::Matrix3d& cov_b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * b.x() - c * b.y();
  ja(1, 2) = c * b.x() - s * b.y();
  Eigen::Matrix3d jb = Eigen::Matrix3d::Identity();
  jb.topLeftCorner<2, 2>() << c, -s, s, c;
  return ja * cov_a * ja.transpose() + jb * cov_b * jb.transpose();
}

/** \brief The covariance of the inverse of `a` (frame A seen from B) from that of `a` (first order). */
inline Eigen::Matrix3d inverseCovariance(const Pose2& a, const Eigen::Matrix3d& cov_a) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  Eigen::Matrix3d j;
  j << -c, -s, s * a.x() - c * a.y(), s, -c, c * a.x() + s * a.y(), 0.0, 0.0, -1.0;
  return j * cov_a * j.transpose();
}

/** \brief The covariance of independent errors: standard deviation `translation` on x and on y [m], `rotation`
  * on theta [rad]. */
inline Eigen::Matrix3d diagonalCovariance(double translation, double rotation) {
  return Eigen::Vector3d(translation * translation, translation * translation, rotation * rotation).asDiagonal();
}

}  // namespace slam
}  // namespace polarscan
