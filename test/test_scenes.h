#pragma once
// Scenes shared by the tests of several libraries.

#include <vector>

#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace test {

/** \brief An L-shaped room (10 x 8 m) with a pillar and a cabinet's side: no symmetry a match could flip to. */
inline simulation::Scene lRoom() {
  simulation::Scene scene;
  const std::vector<Eigen::Vector2d> corners{{-4, -3}, {6, -3}, {6, 1}, {2, 1}, {2, 5}, {-4, 5}};
  for (std::size_t i = 0; i < corners.size(); ++i)
    scene.walls.push_back({corners[i], corners[(i + 1) % corners.size()]});
  scene.discs.push_back({{-1.5, 2.5}, 0.3});
  scene.walls.push_back({{3.5, -3}, {3.5, -2}});  // a cabinet's side
  return scene;
}

}  // namespace test
}  // namespace polarscan
