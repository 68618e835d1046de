#include <polarscan/simulation/pair_generator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <polarscan/common/angle.h>
#include <polarscan/simulation/portable_random.h>

#include "indoor_layout.h"

namespace polarscan {
namespace simulation {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRobotClearance = 0.4;   // robot radius (0.19 m, Lee et al. 2013 M = 0.38 m) plus a margin [m]
constexpr double kWalkerClearance = 0.25; // half a stride plus a leg plus a margin [m]
constexpr double kWalkerSpacing = 0.7;    // closest two walkers' centres get [m]
constexpr double kLegRadius = 0.065;      // leg diameter 0.13 m [m]
constexpr double kFovMargin = 5.0 * kDeg; // keep walkers and doors this far inside the field of view [rad]
constexpr int kMinBeamsOnWalker = 2;    // beams that must hit every walker in both scans
constexpr int kMinBeamsOnDoor = 5;      // beams a moving door must change in both scans
constexpr int kPlacementTries = 300;
constexpr int kSceneTries = 100;

double segmentDistance(const WallSegment& w, const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = w.b - w.a;
  const double t = std::clamp((p - w.a).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
  return (w.a + t * e - p).norm();
}

/** Where the robot and the walkers may be in one layout. */
class FreeSpace {
 public:
  explicit FreeSpace(const IndoorLayout& layout) : layout_(layout) {}

  /** Distance from p to the nearest static surface or door position [m]; <= 0 inside an obstacle. */
  double clearance(const Eigen::Vector2d& p) const {
    bool inside = false;
    for (const Rect& r : layout_.free_space) inside = inside || r.contains(p);
    for (const Rect& r : layout_.solids) inside = inside && !r.contains(p);
    if (!inside) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (const WallSegment& w : layout_.scene.walls) best = std::min(best, segmentDistance(w, p));
    for (const Disc& c : layout_.scene.pillars) best = std::min(best, (p - c.center).norm() - c.radius);
    for (const Door& door : layout_.scene.doors) {  // the whole sweep between the two leaf angles
      const double lo = std::min(door.angle_reference, door.angle_current);
      const double hi = std::max(door.angle_reference, door.angle_current);
      for (double a = lo;; a = std::min(hi, a + 5.0 * kDeg)) {
        const Eigen::Vector2d tip = door.hinge + door.width * Eigen::Vector2d(std::cos(a), std::sin(a));
        best = std::min(best, segmentDistance({door.hinge, tip}, p));
        if (a >= hi) break;
      }
    }
    return best;
  }

  /** A uniform point of the union of `rects` (overlaps count twice). */
  static Eigen::Vector2d sample(const std::vector<Rect>& rects, std::mt19937& rng) {
    double total = 0.0;
    for (const Rect& r : rects) total += r.area();
    double pick = uniformReal(rng, 0.0, total);
    const Rect* chosen = &rects.back();
    for (const Rect& r : rects) {
      if (pick < r.area()) { chosen = &r; break; }
      pick -= r.area();
    }
    return {uniformReal(rng, chosen->x0, chosen->x1), uniformReal(rng, chosen->y0, chosen->y1)};
  }

 private:
  const IndoorLayout& layout_;
};

/** True when p lies within `ranges` of the sensor at `pose`, inside its field of view and not behind a wall. */
bool inView(const Pose2& pose, const RangeSensor& sensor, const Scene& scene, const Eigen::Vector2d& p,
            double range_min, double range_max) {
  const Eigen::Vector2d origin(pose.x, pose.y);
  const double distance = (p - origin).norm();
  if (distance < range_min || distance > range_max) return false;
  const double world_bearing = std::atan2(p.y() - pose.y, p.x() - pose.x);
  const double bearing = wrapAngle(world_bearing - pose.theta);
  if (bearing < sensor.geometry.angle_min + kFovMargin || bearing > sensor.geometry.angleMax() - kFovMargin) return false;
  return castRay(scene, origin, world_bearing) >= distance - 0.3;
}

struct RobotPoses {
  Pose2 reference;
  Pose2 motion;  // current pose in the reference frame
  Pose2 current;
};

bool placeRobot(const IndoorLayout& layout, const FreeSpace& free, const PairGeneratorConfig& config,
                std::mt19937& rng, RobotPoses& out) {
  const Scene reference_scene = layout.scene.at(ScanTime::kReference);
  const Scene current_scene = layout.scene.at(ScanTime::kCurrent);
  for (int t = 0; t < kPlacementTries; ++t) {
    const Eigen::Vector2d p = FreeSpace::sample(layout.robot_space.empty() ? layout.free_space : layout.robot_space, rng);
    if (free.clearance(p) < kRobotClearance) continue;
    Pose2 reference{p.x(), p.y(), uniformReal(rng, -M_PI, M_PI)};
    if (!layout.look_targets.empty()) {
      const Eigen::Vector2d& target =
          layout.look_targets[uniformInt(rng, 0, static_cast<int>(layout.look_targets.size()) - 1)];
      const double distance = (target - p).norm();
      if (distance < layout.look_min_distance || distance > layout.look_max_distance) continue;
      reference.theta = wrapAngle(std::atan2(target.y() - p.y(), target.x() - p.x()) +
                                  uniformReal(rng, -layout.look_spread, layout.look_spread));
    }
    const double step = config.max_translation * std::sqrt(uniform01(rng));
    const double direction = uniformReal(rng, -M_PI, M_PI);
    const Pose2 motion{step * std::cos(direction), step * std::sin(direction),
                       uniformReal(rng, -config.max_rotation, config.max_rotation)};
    const Pose2 current = composePose(reference, motion);
    if (free.clearance({current.x, current.y}) < kRobotClearance) continue;
    bool sees = true;
    for (const Eigen::Vector2d& q : layout.must_see) {
      sees = sees && inView(reference, config.sensor, reference_scene, q, 0.5, layout.look_max_distance) &&
             inView(current, config.sensor, current_scene, q, 0.5, layout.look_max_distance);
    }
    if (!sees) continue;
    out = {reference, relativePose(reference, current), current};
    return true;
  }
  return false;
}

std::array<Disc, 2> legsAt(const Eigen::Vector2d& center, double heading, double spacing, double gait) {
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d half = 0.5 * spacing * (std::cos(gait) * left + std::sin(gait) * forward);
  return {Disc{center + half, kLegRadius}, Disc{center - half, kLegRadius}};
}

bool pathIsFree(const FreeSpace& free, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
  for (int i = 0; i <= steps; ++i)
    if (free.clearance(a + (b - a) * (static_cast<double>(i) / steps)) < kWalkerClearance) return false;
  return true;
}

bool placeWalker(const IndoorLayout& layout, const FreeSpace& free, const PairGeneratorConfig& config,
                 const RobotPoses& robot, const std::vector<Walker>& others, std::mt19937& rng, Walker& out) {
  const Scene reference_scene = layout.scene.at(ScanTime::kReference);
  const Scene current_scene = layout.scene.at(ScanTime::kCurrent);
  const Eigen::Vector2d robot_reference(robot.reference.x, robot.reference.y);
  const Eigen::Vector2d robot_current(robot.current.x, robot.current.y);
  const ScanGeometry& g = config.sensor.geometry;
  for (int t = 0; t < kPlacementTries; ++t) {
    const double distance = uniformReal(rng, config.people_range_min, config.people_range_max);
    const double bearing = robot.reference.theta + uniformReal(rng, g.angle_min + kFovMargin, g.angleMax() - kFovMargin);
    const Eigen::Vector2d start = robot_reference + distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    double heading = uniformReal(rng, -M_PI, M_PI);
    if (!layout.walk_axes.empty()) {
      const double axis = layout.walk_axes[uniformInt(rng, 0, static_cast<int>(layout.walk_axes.size()) - 1)];
      heading = axis + (uniform01(rng) < 0.5 ? 0.0 : M_PI) + uniformReal(rng, -25.0, 25.0) * kDeg;
    }
    const double step = uniformReal(rng, config.step_min, config.step_max);
    const Eigen::Vector2d end = start + step * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    if (!pathIsFree(free, start, end)) continue;
    if (!inView(robot.reference, config.sensor, reference_scene, start, config.people_range_min, config.people_range_max) ||
        !inView(robot.current, config.sensor, current_scene, end, config.people_range_min, config.people_range_max))
      continue;
    if ((start - robot_current).norm() < kRobotClearance + kWalkerClearance ||
        (end - robot_reference).norm() < kRobotClearance + kWalkerClearance)
      continue;
    bool apart = true;
    for (const Walker& other : others) {
      apart = apart && (other.center(ScanTime::kReference) - start).norm() >= kWalkerSpacing &&
              (other.center(ScanTime::kCurrent) - end).norm() >= kWalkerSpacing;
    }
    if (!apart) continue;
    const double spacing = uniformReal(rng, 0.2, 0.3);
    out.legs_reference = legsAt(start, heading, spacing, uniformReal(rng, -60.0, 60.0) * kDeg);
    out.legs_current = legsAt(end, heading, spacing, uniformReal(rng, -60.0, 60.0) * kDeg);
    return true;
  }
  return false;
}

/** Beams of a noise-free scan from `pose` whose return lies on one of `legs`. */
int beamsOn(const Scene& scene, const Pose2& pose, const ScanGeometry& geometry, const std::array<Disc, 2>& legs) {
  const Eigen::Vector2d origin(pose.x, pose.y);
  int hits = 0;
  for (std::size_t i = 0; i < geometry.beam_count; ++i) {
    const double bearing = pose.theta + geometry.bearing(i);
    const double r = castRay(scene, origin, bearing);
    if (!std::isfinite(r)) continue;
    const Eigen::Vector2d hit = origin + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    for (const Disc& leg : legs) hits += (hit - leg.center).norm() <= leg.radius + 1e-6 ? 1 : 0;
  }
  return hits;
}

/** True when every walker occludes the walls in both scans (Lee et al. 2013, Appendix A scenario). */
bool walkersAreSeen(const DynamicScene& scene, const RobotPoses& robot, const ScanGeometry& geometry) {
  const Scene reference = scene.at(ScanTime::kReference), current = scene.at(ScanTime::kCurrent);
  for (const Walker& w : scene.walkers) {
    if (beamsOn(reference, robot.reference, geometry, w.legs_reference) < kMinBeamsOnWalker ||
        beamsOn(current, robot.current, geometry, w.legs_current) < kMinBeamsOnWalker)
      return false;
  }
  return true;
}

/** Beams of a noise-free scan at `time` whose return changes by more than 0.1 m were door `door` at its
  * angle of the other scan. */
int beamsChangedByDoor(const DynamicScene& scene, std::size_t door, ScanTime time, const Pose2& pose,
                       const RangeSensor& sensor) {
  DynamicScene swapped = scene;
  std::swap(swapped.doors[door].angle_reference, swapped.doors[door].angle_current);
  const Scene actual = scene.at(time), other = swapped.at(time);
  const Eigen::Vector2d origin(pose.x, pose.y);
  const auto seen = [&](const Scene& s, double bearing) {
    const double r = castRay(s, origin, bearing);
    return r <= sensor.range_max ? r : std::numeric_limits<double>::infinity();
  };
  int changed = 0;
  for (std::size_t i = 0; i < sensor.geometry.beam_count; ++i) {
    const double bearing = pose.theta + sensor.geometry.bearing(i);
    const double a = seen(actual, bearing), b = seen(other, bearing);
    changed += (std::isinf(a) != std::isinf(b) || std::abs(a - b) > 0.1) ? 1 : 0;
  }
  return changed;
}

/** True when every moving door changes both scans visibly. */
bool doorsAreSeen(const DynamicScene& scene, const RobotPoses& robot, const RangeSensor& sensor) {
  for (std::size_t d = 0; d < scene.doors.size(); ++d) {
    if (scene.doors[d].moves() &&
        (beamsChangedByDoor(scene, d, ScanTime::kReference, robot.reference, sensor) < kMinBeamsOnDoor ||
         beamsChangedByDoor(scene, d, ScanTime::kCurrent, robot.current, sensor) < kMinBeamsOnDoor))
      return false;
  }
  return true;
}

void checkRange(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("PairGeneratorConfig: ") + what);
}

}  // namespace

void PairGeneratorConfig::validate() const {
  sensor.geometry.validate();
  checkRange(sensor.noise_sigma >= 0.0 && std::isfinite(sensor.noise_sigma), "sensor.noise_sigma must be finite and >= 0 [m]");
  checkRange(sensor.range_min >= 0.0 && sensor.range_min < sensor.range_max && std::isfinite(sensor.range_max),
             "sensor range limits must satisfy 0 <= range_min < range_max < inf [m]");
  checkRange(!families.empty(), "families must not be empty");
  checkRange(max_translation >= 0.0 && max_translation <= 2.0, "max_translation must be in [0, 2] m");
  checkRange(max_rotation >= 0.0 && max_rotation <= 0.5 * M_PI, "max_rotation must be in [0, pi/2] rad");
  checkRange(people_min >= 0 && people_min <= people_max && people_max <= 20, "need 0 <= people_min <= people_max <= 20");
  checkRange(crowd_min >= 0 && crowd_min <= crowd_max && crowd_max <= 20, "need 0 <= crowd_min <= crowd_max <= 20");
  checkRange(step_min >= 0.0 && step_min <= step_max && step_max <= 3.0, "need 0 <= step_min <= step_max <= 3 m");
  checkRange(people_range_min >= 0.3 && people_range_min < people_range_max && people_range_max <= sensor.range_max,
             "need 0.3 <= people_range_min < people_range_max <= sensor.range_max [m]");
}

PairGenerator::PairGenerator(const PairGeneratorConfig& config) : config_(config) { config_.validate(); }

ScanPair PairGenerator::generate(std::size_t index) const {
  std::mt19937 rng = seededEngine(config_.seed, index);
  ScanPair pair;
  pair.family = config_.families[index % config_.families.size()];
  const bool dynamic = pair.family != SceneFamily::kStatic;
  constexpr SceneFamily kGeometries[] = {SceneFamily::kCorridor, SceneFamily::kOffice, SceneFamily::kHall,
                                         SceneFamily::kJunction};
  pair.layout = dynamic ? pair.family : kGeometries[uniformInt(rng, 0, 3)];
  const int walkers = !dynamic ? 0
                      : pair.layout == SceneFamily::kHall ? uniformInt(rng, config_.crowd_min, config_.crowd_max)
                                                          : uniformInt(rng, config_.people_min, config_.people_max);
  char id[64];
  std::snprintf(id, sizeof id, "%s_%05zu", toString(pair.family).c_str(), index);
  pair.id = id;

  for (int attempt = 0; attempt < kSceneTries; ++attempt) {
    IndoorLayout layout = buildLayout(pair.layout, dynamic, rng);
    const FreeSpace free(layout);
    RobotPoses robot;
    if (!placeRobot(layout, free, config_, rng, robot)) continue;
    bool placed = true;
    for (int i = 0; i < walkers && placed; ++i) {
      Walker walker;
      placed = placeWalker(layout, free, config_, robot, layout.scene.walkers, rng, walker);
      if (placed) layout.scene.walkers.push_back(walker);
    }
    if (!placed || !walkersAreSeen(layout.scene, robot, config_.sensor.geometry) ||
        !doorsAreSeen(layout.scene, robot, config_.sensor))
      continue;
    pair.scene = std::move(layout.scene);
    pair.reference_pose = robot.reference;
    pair.current_pose = robot.current;
    pair.truth = robot.motion;
    pair.movers = pair.scene.moverCount();
    pair.reference = castScan(pair.scene.at(ScanTime::kReference), robot.reference, config_.sensor, &rng);
    pair.current = castScan(pair.scene.at(ScanTime::kCurrent), robot.current, config_.sensor, &rng);
    return pair;
  }
  throw std::runtime_error("PairGenerator: could not place the robot and " + std::to_string(walkers) +
                           " walkers in a " + toString(pair.layout) + " scene for pair " + pair.id +
                           " (too many people for people_range_min/max?)");
}

std::vector<ScanPair> generatePairs(const PairGeneratorConfig& config, std::size_t n) {
  const PairGenerator generator(config);
  std::vector<ScanPair> pairs;
  pairs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) pairs.push_back(generator.generate(i));
  return pairs;
}

}  // namespace simulation
}  // namespace polarscan
