#pragma once

#include <string>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/simulation/dynamic_scene.h>
#include <polarscan/simulation/ray_caster.h>
#include <polarscan/simulation/scene_family.h>

namespace polarscan {
namespace simulation {

/** \brief Two simulated scans of one scene with their known relative pose. */
struct ScanPair {
  std::string id;                              ///< "<family>_<index, 5 digits>", e.g. "office_00017"
  SceneFamily family = SceneFamily::kStatic;   ///< what the pair tests
  SceneFamily layout = SceneFamily::kCorridor; ///< the geometry built (== family unless family is kStatic)
  PolarScan reference;                         ///< scan taken at reference_pose of scene.at(kReference)
  PolarScan current;                           ///< scan taken at current_pose of scene.at(kCurrent)
  Pose2 truth;      ///< current sensor pose in the reference sensor frame [m, m, rad]
  int movers = 0;   ///< moving objects: walkers plus moving doors (0 for kStatic)
  DynamicScene scene;   ///< the world the scans were cast in
  Pose2 reference_pose; ///< reference sensor pose [world frame]
  Pose2 current_pose;   ///< current sensor pose [world frame]; = composePose(reference_pose, truth)
};

}  // namespace simulation
}  // namespace polarscan
