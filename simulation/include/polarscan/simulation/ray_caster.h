#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {
namespace simulation {

/** \brief A 2D rigid pose: position [m] and heading [rad] in the world frame. */
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/** \brief The pose of `b` expressed in the frame of `a` (a^-1 * b). */
Pose2 relativePose(const Pose2& a, const Pose2& b);

/** \brief The pose `b`, given in the frame of `a`, in the frame `a` is given in (a * b); inverse of relativePose. */
Pose2 composePose(const Pose2& a, const Pose2& b);

/** \brief A wall: the line segment from a to b [m, world frame]. */
struct WallSegment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

/** \brief A round obstacle (a pillar, a person's leg) [m, world frame]. */
struct Disc {
  Eigen::Vector2d center;
  double radius = 0.0;
};

/** \brief What a scanner sees: walls and discs. */
struct Scene {
  std::vector<WallSegment> walls;
  std::vector<Disc> discs;
};

/** \brief How a simulated scanner measures. */
struct RangeSensor {
  ScanGeometry geometry = ScanGeometry::centered(181, M_PI);
  double range_min = 0.1;    ///< [m]; closer returns are dropped (NaN)
  double range_max = 10.0;   ///< [m]; no return beyond it (NaN)
  double noise_sigma = 0.0;  ///< standard deviation of additive Gaussian range noise [m]; >= 0

  /** \brief A sensor with the grid and range limits of a known model and the given noise. */
  static RangeSensor fromModel(SensorModel model, double noise_sigma = 0.0);
};

/** \brief Ray-casts every beam of `sensor` from `pose` into `scene`: nearest hit, NaN for no return.
  * `rng` is used only when sensor.noise_sigma > 0 (it may then not be null); the noise is drawn with
  * standardNormal() (portable_random.h), one draw per beam with a return, so it is reproducible.
  */
PolarScan castScan(const Scene& scene, const Pose2& pose, const RangeSensor& sensor, std::mt19937* rng = nullptr);

/** \brief Range along a ray from `origin` in direction `bearing` [rad] to the nearest surface, or +inf. */
double castRay(const Scene& scene, const Eigen::Vector2d& origin, double bearing);

}  // namespace simulation
}  // namespace polarscan
