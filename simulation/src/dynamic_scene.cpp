#include <polarscan/simulation/dynamic_scene.h>

#include <cmath>

namespace polarscan {
namespace simulation {

WallSegment Door::leaf(ScanTime time) const {
  const double angle = time == ScanTime::kReference ? angle_reference : angle_current;
  return {hinge, hinge + width * Eigen::Vector2d(std::cos(angle), std::sin(angle))};
}

bool Door::moves() const { return angle_reference != angle_current; }

Eigen::Vector2d Walker::center(ScanTime time) const {
  const auto& legs = time == ScanTime::kReference ? legs_reference : legs_current;
  return 0.5 * (legs[0].center + legs[1].center);
}

double Walker::displacement() const { return (center(ScanTime::kCurrent) - center(ScanTime::kReference)).norm(); }

Scene DynamicScene::at(ScanTime time) const {
  Scene scene;
  scene.walls = walls;
  scene.discs = pillars;
  for (const Door& door : doors) scene.walls.push_back(door.leaf(time));
  for (const Walker& walker : walkers) {
    const auto& legs = time == ScanTime::kReference ? walker.legs_reference : walker.legs_current;
    scene.discs.insert(scene.discs.end(), legs.begin(), legs.end());
  }
  return scene;
}

Scene DynamicScene::staticPart() const {
  Scene scene;
  scene.walls = walls;
  scene.discs = pillars;
  for (const Door& door : doors)
    if (!door.moves()) scene.walls.push_back(door.leaf(ScanTime::kReference));
  return scene;
}

int DynamicScene::moverCount() const {
  int count = static_cast<int>(walkers.size());
  for (const Door& door : doors) count += door.moves() ? 1 : 0;
  return count;
}

}  // namespace simulation
}  // namespace polarscan
