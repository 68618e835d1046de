#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace simulation {

/** \brief The two moments of a scan pair. */
enum class ScanTime { kReference, kCurrent };

/** \brief A door leaf: a wall segment of length `width` rotating about `hinge`.
  *
  * The leaf points from the hinge in direction `angle` [rad, world frame]; it is closed at closed_angle.
  */
struct Door {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();  ///< [m, world frame]
  double width = 0.9;                               ///< leaf length [m]; > 0
  double angle_reference = 0.0;                     ///< leaf direction at the reference scan [rad]
  double angle_current = 0.0;                       ///< leaf direction at the current scan [rad]

  /** \brief The leaf as a wall at a scan time. */
  WallSegment leaf(ScanTime time) const;
  /** \brief True when the leaf is at a different angle in the two scans. */
  bool moves() const;
};

/** \brief A walking person seen at leg height: two discs at each scan time. */
struct Walker {
  std::array<Disc, 2> legs_reference;
  std::array<Disc, 2> legs_current;

  /** \brief Midpoint between the legs at a scan time [m, world frame]. */
  Eigen::Vector2d center(ScanTime time) const;
  /** \brief Distance walked between the scans: how far the leg midpoint moved [m]. */
  double displacement() const;
};

/** \brief A scene at two moments: static walls and pillars, doors and walkers that may differ. */
struct DynamicScene {
  std::vector<WallSegment> walls;  ///< static walls, including furniture outlines
  std::vector<Disc> pillars;       ///< static round obstacles
  std::vector<Door> doors;
  std::vector<Walker> walkers;

  /** \brief What the scanner sees at a scan time. */
  Scene at(ScanTime time) const;
  /** \brief Only what never moves (walls, pillars, doors that keep their angle). */
  Scene staticPart() const;
  /** \brief Number of moving objects: walkers plus doors that move. */
  int moverCount() const;
};

}  // namespace simulation
}  // namespace polarscan
