#include "indoor_layout.h"

#include <cmath>
#include <stdexcept>

#include <polarscan/simulation/portable_random.h>

namespace polarscan {
namespace simulation {

namespace {

constexpr double kDeg = M_PI / 180.0;

void addPolyline(std::vector<WallSegment>& walls, const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) walls.push_back({points[i - 1], points[i]});
}

void addBox(IndoorLayout& layout, const Rect& r) {
  addPolyline(layout.scene.walls, {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}, {r.x0, r.y0}});
  layout.solids.push_back(r);
}

/** One long wall along x at height y from x0 to x1, with door recesses of `depth_sign` (+1: towards +y). */
std::vector<Eigen::Vector2d> recessedWall(double x0, double x1, double y, double depth_sign, std::mt19937& rng) {
  std::vector<Eigen::Vector2d> points{{x0, y}};
  double x = x0 + uniformReal(rng, 0.8, 3.0);
  while (true) {
    const double width = uniformReal(rng, 0.9, 1.3);
    if (x + width > x1 - 0.8) break;
    const double depth = depth_sign * uniformReal(rng, 0.15, 0.4);
    points.insert(points.end(), {{x, y}, {x, y + depth}, {x + width, y + depth}, {x + width, y}});
    x += width + uniformReal(rng, 1.5, 4.0);
  }
  points.push_back({x1, y});
  return points;
}

IndoorLayout corridor(std::mt19937& rng) {
  IndoorLayout layout;
  const double length = uniformReal(rng, 10.0, 20.0);
  const double width = uniformReal(rng, 1.8, 3.0);
  auto& walls = layout.scene.walls;
  addPolyline(walls, recessedWall(0.0, length, 0.0, -1.0, rng));
  addPolyline(walls, recessedWall(0.0, length, width, +1.0, rng));
  walls.push_back({{0.0, 0.0}, {0.0, width}});
  walls.push_back({{length, 0.0}, {length, width}});
  layout.free_space = {{0.0, 0.0, length, width}};
  layout.look_targets = {{1000.0, 0.5 * width}, {-1000.0, 0.5 * width}};
  layout.look_spread = 20.0 * kDeg;
  layout.walk_axes = {0.0};
  return layout;
}

bool overlaps(const Rect& a, const Rect& b, double margin) {
  return a.x0 < b.x1 + margin && b.x0 < a.x1 + margin && a.y0 < b.y1 + margin && b.y0 < a.y1 + margin;
}

/** A desk or cabinet against the left, bottom or right wall of the room [0, w] x [0, d]. */
Rect furniturePiece(double w, double d, std::mt19937& rng) {
  const bool desk = uniform01(rng) < 0.6;
  const double along = desk ? uniformReal(rng, 1.2, 1.8) : uniformReal(rng, 0.8, 1.2);
  const double deep = desk ? uniformReal(rng, 0.6, 0.8) : uniformReal(rng, 0.4, 0.5);
  const double gap = uniformReal(rng, 0.02, 0.1);
  switch (uniformInt(rng, 0, 2)) {
    case 0: {  // left wall
      const double y = uniformReal(rng, 0.2, std::max(0.2, d - along - 0.2));
      return {gap, y, gap + deep, y + along};
    }
    case 1: {  // bottom wall
      const double x = uniformReal(rng, 0.2, std::max(0.2, w - along - 0.2));
      return {x, gap, x + along, gap + deep};
    }
    default: {  // right wall
      const double y = uniformReal(rng, 0.2, std::max(0.2, d - along - 0.2));
      return {w - gap - deep, y, w - gap, y + along};
    }
  }
}

IndoorLayout office(bool moving_door, std::mt19937& rng) {
  IndoorLayout layout;
  const double w = uniformReal(rng, 4.0, 7.0);
  const double d = uniformReal(rng, 3.5, 6.0);
  const double door_width = uniformReal(rng, 0.8, 1.0);
  const double door_x = uniformReal(rng, 0.6, w - 0.6 - door_width);
  const double hall_width = uniformReal(rng, 1.5, 2.5);
  const double x_min = -uniformReal(rng, 1.5, 4.0), x_max = w + uniformReal(rng, 1.5, 4.0);
  auto& walls = layout.scene.walls;
  addPolyline(walls, {{0.0, d}, {0.0, 0.0}, {w, 0.0}, {w, d}});                  // room
  walls.push_back({{x_min, d}, {door_x, d}});                                     // room / corridor wall
  walls.push_back({{door_x + door_width, d}, {x_max, d}});
  addPolyline(walls, {{x_min, d}, {x_min, d + hall_width}, {x_max, d + hall_width}, {x_max, d}});  // corridor

  // The leaf swings into the room; closed it spans the opening.
  const bool hinge_left = uniform01(rng) < 0.5;
  Door door;
  door.width = door_width;
  door.hinge = {hinge_left ? door_x : door_x + door_width, d};
  const double closed = hinge_left ? 0.0 : M_PI;
  const double into_room = hinge_left ? -1.0 : 1.0;
  const double ajar = into_room * uniformReal(rng, 0.0, 10.0) * kDeg;
  const double open = into_room * uniformReal(rng, 60.0, 100.0) * kDeg;
  if (moving_door) {
    const bool opening = uniform01(rng) < 0.5;
    door.angle_reference = closed + (opening ? ajar : open);
    door.angle_current = closed + (opening ? open : ajar);
  } else {
    door.angle_reference = door.angle_current = closed + into_room * uniformReal(rng, 0.0, 100.0) * kDeg;
  }
  layout.scene.doors.push_back(door);

  const Eigen::Vector2d opening(door_x + 0.5 * door_width, d);
  const int pieces = uniformInt(rng, 2, 4);
  for (int i = 0, tries = 0; i < pieces && tries < 50; ++tries) {
    const Rect piece = furniturePiece(w, d, rng);
    bool fits = piece.x1 <= w && piece.y1 <= d;
    for (const Rect& other : layout.solids) fits = fits && !overlaps(piece, other, 0.5);
    const Eigen::Vector2d nearest(std::min(std::max(opening.x(), piece.x0), piece.x1),
                                  std::min(std::max(opening.y(), piece.y0), piece.y1));
    fits = fits && (nearest - opening).norm() > door_width + 0.4;
    if (!fits) continue;
    addBox(layout, piece);
    ++i;
  }
  layout.free_space = {{0.0, 0.0, w, d}, {x_min, d, x_max, d + hall_width}};
  layout.robot_space = {layout.free_space.front()};
  layout.look_targets = {opening};
  layout.look_spread = 35.0 * kDeg;
  layout.look_min_distance = 1.0;
  layout.look_max_distance = 6.0;
  layout.must_see = {opening};
  return layout;
}

IndoorLayout hall(std::mt19937& rng) {
  IndoorLayout layout;
  const double w = uniformReal(rng, 8.0, 16.0);
  const double d = uniformReal(rng, 6.0, 12.0);
  addPolyline(layout.scene.walls, {{0.0, 0.0}, {w, 0.0}, {w, d}, {0.0, d}, {0.0, 0.0}});
  const double spacing_x = uniformReal(rng, 3.0, 5.0), spacing_y = uniformReal(rng, 3.0, 5.0);
  const bool round = uniform01(rng) < 0.5;
  const double size = round ? uniformReal(rng, 0.2, 0.35) : uniformReal(rng, 0.2, 0.3);  // radius / half side
  const int columns = std::max(1, static_cast<int>((w - 3.0) / spacing_x) + 1);
  const int rows = std::max(1, static_cast<int>((d - 3.0) / spacing_y) + 1);
  const double x0 = 0.5 * (w - (columns - 1) * spacing_x), y0 = 0.5 * (d - (rows - 1) * spacing_y);
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      const Eigen::Vector2d c(x0 + i * spacing_x, y0 + j * spacing_y);
      if (round)
        layout.scene.pillars.push_back({c, size});
      else
        addBox(layout, {c.x() - size, c.y() - size, c.x() + size, c.y() + size});
    }
  }
  layout.free_space = {{0.0, 0.0, w, d}};
  layout.look_targets = {{0.5 * w, 0.5 * d}};
  layout.look_spread = 60.0 * kDeg;
  return layout;
}

IndoorLayout junction(std::mt19937& rng) {
  IndoorLayout layout;
  const bool tee = uniform01(rng) < 0.5;
  const double main_length = uniformReal(rng, 10.0, 18.0), main_width = uniformReal(rng, 1.8, 3.0);
  const double branch_length = uniformReal(rng, 5.0, 10.0), branch_width = uniformReal(rng, 1.8, 3.0);
  const double bx = tee ? uniformReal(rng, 0.3, 0.7) * main_length : main_length - branch_width;
  const double top = main_width + branch_length;
  auto& walls = layout.scene.walls;
  walls.push_back({{0.0, 0.0}, {main_length, 0.0}});
  addPolyline(walls, {{0.0, 0.0}, {0.0, main_width}, {bx, main_width}, {bx, top}, {bx + branch_width, top}});
  if (tee)
    addPolyline(walls, {{bx + branch_width, top}, {bx + branch_width, main_width}, {main_length, main_width},
                        {main_length, 0.0}});
  else
    walls.push_back({{main_length, 0.0}, {main_length, top}});
  layout.free_space = {{0.0, 0.0, main_length, main_width}, {bx, main_width, bx + branch_width, top}};
  layout.look_targets = {{bx + 0.5 * branch_width, 0.5 * main_width}};
  layout.look_spread = 35.0 * kDeg;
  layout.look_min_distance = 1.5;
  layout.look_max_distance = 6.0;
  layout.walk_axes = {0.0, 0.5 * M_PI};
  return layout;
}

}  // namespace

IndoorLayout buildLayout(SceneFamily layout, bool moving_door, std::mt19937& rng) {
  switch (layout) {
    case SceneFamily::kCorridor: return corridor(rng);
    case SceneFamily::kOffice: return office(moving_door, rng);
    case SceneFamily::kHall: return hall(rng);
    case SceneFamily::kJunction: return junction(rng);
    case SceneFamily::kStatic: break;
  }
  throw std::invalid_argument("buildLayout: kStatic is not a geometry");
}

}  // namespace simulation
}  // namespace polarscan
