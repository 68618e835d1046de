#include <polarscan/simulation/scene_family.h>

#include <sstream>
#include <stdexcept>

namespace polarscan {
namespace simulation {

std::string toString(SceneFamily family) {
  switch (family) {
    case SceneFamily::kCorridor: return "corridor";
    case SceneFamily::kOffice: return "office";
    case SceneFamily::kHall: return "hall";
    case SceneFamily::kJunction: return "junction";
    case SceneFamily::kStatic: return "static";
  }
  throw std::invalid_argument("toString: unknown SceneFamily value");
}

std::vector<SceneFamily> allSceneFamilies() {
  return {SceneFamily::kCorridor, SceneFamily::kOffice, SceneFamily::kHall, SceneFamily::kJunction,
          SceneFamily::kStatic};
}

SceneFamily parseSceneFamily(const std::string& name) {
  for (SceneFamily f : allSceneFamilies())
    if (toString(f) == name) return f;
  throw std::invalid_argument("unknown scene family '" + name +
                              "' (valid: corridor, office, hall, junction, static, or all)");
}

std::vector<SceneFamily> parseSceneFamilies(const std::string& list) {
  if (list == "all") return allSceneFamilies();
  std::vector<SceneFamily> families;
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) families.push_back(parseSceneFamily(name));
  if (families.empty()) throw std::invalid_argument("empty list of scene families");
  return families;
}

}  // namespace simulation
}  // namespace polarscan
