#pragma once

#include <string>
#include <vector>

namespace polarscan {
namespace simulation {

/** \brief The kinds of indoor scene the pair generator builds (issue 4, Simulator). */
enum class SceneFamily {
  kCorridor,  ///< a corridor with door recesses; people walk along it
  kOffice,    ///< a room with furniture and a door that opens or closes between the two scans
  kHall,      ///< a large room with pillars and a crowd
  kJunction,  ///< an L or T junction of two corridors
  kStatic,    ///< any of the geometries above with nothing moving (control scenes)
};

/** \brief "corridor", "office", "hall", "junction" or "static". */
std::string toString(SceneFamily family);

/** \brief Inverse of toString(); throws std::invalid_argument naming the bad value and the valid ones. */
SceneFamily parseSceneFamily(const std::string& name);

/** \brief All families in declaration order. */
std::vector<SceneFamily> allSceneFamilies();

/** \brief Parses a comma-separated list ("corridor,office"); "all" gives allSceneFamilies(). Throws
  * std::invalid_argument on an empty list or an unknown name.
  */
std::vector<SceneFamily> parseSceneFamilies(const std::string& list);

}  // namespace simulation
}  // namespace polarscan
