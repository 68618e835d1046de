#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <polarscan/simulation/pair_generator.h>

using namespace polarscan;
using namespace polarscan::simulation;

namespace {

double segmentDistance(const WallSegment& w, const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = w.b - w.a;
  const double t = std::clamp((p - w.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (w.a + t * e - p).norm();
}

/** Distance from p to the nearest surface of the scene (negative inside a disc). */
double surfaceDistance(const Scene& scene, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const WallSegment& w : scene.walls) best = std::min(best, segmentDistance(w, p));
  for (const Disc& c : scene.discs) best = std::min(best, (p - c.center).norm() - c.radius);
  return best;
}


PairGeneratorConfig noiseFree() {
  PairGeneratorConfig config;
  config.sensor.noise_sigma = 0.0;
  config.seed = 42;
  return config;
}

std::vector<ScanPair> pairsOf(PairGeneratorConfig config, SceneFamily family, std::size_t n) {
  config.families = {family};
  return generatePairs(config, n);
}

void expectSameScan(const PolarScan& a, const PolarScan& b, const std::string& what) {
  ASSERT_EQ(a.geometry, b.geometry) << what;
  ASSERT_EQ(a.ranges.size(), b.ranges.size()) << what;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    if (std::isnan(a.ranges[i]))
      ASSERT_TRUE(std::isnan(b.ranges[i])) << what << " beam " << i;
    else
      ASSERT_EQ(a.ranges[i], b.ranges[i]) << what << " beam " << i;
  }
}

}  // namespace

TEST(PairGenerator, SameSeedSamePairsAnyOrder) {
  PairGeneratorConfig config;
  config.seed = 123;
  const std::vector<ScanPair> a = generatePairs(config, 10), b = generatePairs(config, 10);
  const PairGenerator generator(config);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const ScanPair alone = generator.generate(i);
    for (const ScanPair* other : {&b[i], &alone}) {
      EXPECT_EQ(a[i].id, other->id);
      EXPECT_EQ(a[i].family, other->family);
      EXPECT_EQ(a[i].movers, other->movers);
      EXPECT_EQ(a[i].truth.x, other->truth.x);
      EXPECT_EQ(a[i].truth.y, other->truth.y);
      EXPECT_EQ(a[i].truth.theta, other->truth.theta);
      expectSameScan(a[i].reference, other->reference, a[i].id + " reference");
      expectSameScan(a[i].current, other->current, a[i].id + " current");
    }
  }
}

TEST(PairGenerator, DifferentSeedDifferentPairs) {
  PairGeneratorConfig config;
  config.seed = 1;
  const std::vector<ScanPair> a = generatePairs(config, 5);
  config.seed = 2;
  const std::vector<ScanPair> b = generatePairs(config, 5);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);  // ids name the family and the index only
    EXPECT_NE(a[i].truth.x, b[i].truth.x);
    std::size_t differing = 0;
    for (std::size_t k = 0; k < a[i].reference.ranges.size(); ++k)
      differing += a[i].reference.ranges[k] != b[i].reference.ranges[k] ? 1 : 0;  // NaN != NaN counts too
    EXPECT_GT(differing, a[i].reference.ranges.size() / 2) << a[i].id;
  }
}

TEST(PairGenerator, FamiliesRoundRobinAndIds) {
  PairGeneratorConfig config;
  config.families = {SceneFamily::kHall, SceneFamily::kStatic};
  const std::vector<ScanPair> pairs = generatePairs(config, 4);
  EXPECT_EQ(pairs[0].id, "hall_00000");
  EXPECT_EQ(pairs[1].id, "static_00001");
  EXPECT_EQ(pairs[2].family, SceneFamily::kHall);
  EXPECT_EQ(pairs[3].family, SceneFamily::kStatic);
  EXPECT_EQ(pairs[0].layout, SceneFamily::kHall);
  EXPECT_NE(pairs[1].layout, SceneFamily::kStatic);
}

TEST(PairGenerator, TruthReproducesTheScans) {
  for (const ScanPair& pair : generatePairs(noiseFree(), 25)) {
    const RangeSensor sensor = noiseFree().sensor;
    const Pose2 current = composePose(pair.reference_pose, pair.truth);
    EXPECT_NEAR(current.x, pair.current_pose.x, 1e-12);
    EXPECT_NEAR(current.y, pair.current_pose.y, 1e-12);
    EXPECT_NEAR(current.theta, pair.current_pose.theta, 1e-12);
    expectSameScan(castScan(pair.scene.at(ScanTime::kReference), pair.reference_pose, sensor), pair.reference,
                   pair.id + " reference");
    expectSameScan(castScan(pair.scene.at(ScanTime::kCurrent), current, sensor), pair.current, pair.id + " current");
  }
}

TEST(PairGenerator, TruthMapsStaticPointsOfTheCurrentScanOntoTheWalls) {
  for (const ScanPair& pair : generatePairs(noiseFree(), 25)) {
    const Scene walls = pair.scene.staticPart();
    const Scene now = pair.scene.at(ScanTime::kCurrent);
    std::size_t on_walls = 0;
    for (std::size_t i = 0; i < pair.current.ranges.size(); ++i) {
      if (std::isnan(pair.current.ranges[i])) continue;
      // The point in the current sensor frame, then through the truth into the reference frame, then the world.
      const double bearing = pair.current.geometry.bearing(i);
      const double r = pair.current.ranges[i];
      const Pose2 in_reference = composePose(pair.truth, {r * std::cos(bearing), r * std::sin(bearing), 0.0});
      const Pose2 world = composePose(pair.reference_pose, in_reference);
      const Eigen::Vector2d p(world.x, world.y);
      ASSERT_LT(std::abs(surfaceDistance(now, p)), 1e-4) << pair.id << " beam " << i;
      on_walls += std::abs(surfaceDistance(walls, p)) < 1e-4 ? 1 : 0;
    }
    EXPECT_GT(on_walls, pair.current.ranges.size() / 2) << pair.id;
  }
}

TEST(PairGenerator, RangesAreNanOrWithinLimits) {
  for (SensorModel model : {SensorModel::kHokuyoUtm30lx_181, SensorModel::kHokuyoUtm30lx, SensorModel::kSickLms200_361}) {
    PairGeneratorConfig config;
    config.sensor = RangeSensor::fromModel(model, 0.01);
    config.seed = 9;
    for (const ScanPair& pair : generatePairs(config, 10)) {
      for (const PolarScan* scan : {&pair.reference, &pair.current}) {
        ASSERT_EQ(scan->geometry, sensorSpec(model).geometry);
        ASSERT_EQ(scan->ranges.size(), scan->geometry.beam_count);
        EXPECT_GT(scan->validCount(), scan->ranges.size() / 2) << pair.id;
        for (float r : scan->ranges) {
          if (std::isnan(r)) continue;
          ASSERT_TRUE(std::isfinite(r)) << pair.id;
          ASSERT_GE(r, config.sensor.range_min) << pair.id;
          ASSERT_LE(r, config.sensor.range_max) << pair.id;
        }
      }
    }
  }
}

TEST(PairGenerator, RobotMotionWithinBoundsAndInFreeSpace) {
  PairGeneratorConfig config;
  config.max_translation = 0.2;
  config.max_rotation = 0.1;
  double largest_step = 0.0, largest_turn = 0.0;
  for (const ScanPair& pair : generatePairs(config, 40)) {
    const double step = std::hypot(pair.truth.x, pair.truth.y);
    EXPECT_LE(step, config.max_translation + 1e-12) << pair.id;
    EXPECT_LE(std::abs(pair.truth.theta), config.max_rotation + 1e-12) << pair.id;
    largest_step = std::max(largest_step, step);
    largest_turn = std::max(largest_turn, std::abs(pair.truth.theta));
    for (auto [time, pose] : {std::make_pair(ScanTime::kReference, pair.reference_pose),
                              std::make_pair(ScanTime::kCurrent, pair.current_pose)}) {
      EXPECT_GT(surfaceDistance(pair.scene.at(time), {pose.x, pose.y}), 0.19) << pair.id;  // robot radius
    }
  }
  EXPECT_GT(largest_step, 0.5 * config.max_translation);  // the bounds are used, not just respected
  EXPECT_GT(largest_turn, 0.5 * config.max_rotation);
}

TEST(PairGenerator, WalkersMoveTheStatedDistanceInFreeSpaceAndInView) {
  PairGeneratorConfig config = noiseFree();
  for (const ScanPair& pair : generatePairs(config, 40)) {
    if (pair.family == SceneFamily::kStatic) continue;
    const int doors_moving = pair.movers - static_cast<int>(pair.scene.walkers.size());
    EXPECT_EQ(doors_moving, pair.family == SceneFamily::kOffice ? 1 : 0) << pair.id;
    const int lo = pair.family == SceneFamily::kHall ? config.crowd_min : config.people_min;
    const int hi = pair.family == SceneFamily::kHall ? config.crowd_max : config.people_max;
    EXPECT_GE(static_cast<int>(pair.scene.walkers.size()), lo) << pair.id;
    EXPECT_LE(static_cast<int>(pair.scene.walkers.size()), hi) << pair.id;
    Scene fixed = pair.scene.staticPart();
    for (const Door& door : pair.scene.doors) {
      fixed.walls.push_back(door.leaf(ScanTime::kReference));
      fixed.walls.push_back(door.leaf(ScanTime::kCurrent));
    }
    for (std::size_t k = 0; k < pair.scene.walkers.size(); ++k) {
      const Walker& walker = pair.scene.walkers[k];
      EXPECT_GE(walker.displacement(), config.step_min - 1e-9) << pair.id;
      EXPECT_LE(walker.displacement(), config.step_max + 1e-9) << pair.id;
      for (auto [time, pose] : {std::make_pair(ScanTime::kReference, pair.reference_pose),
                                std::make_pair(ScanTime::kCurrent, pair.current_pose)}) {
        const auto& legs = time == ScanTime::kReference ? walker.legs_reference : walker.legs_current;
        const double spacing = (legs[0].center - legs[1].center).norm();
        EXPECT_GE(spacing, 0.2 - 1e-9);
        EXPECT_LE(spacing, 0.3 + 1e-9);
        for (const Disc& leg : legs) {
          EXPECT_NEAR(2.0 * leg.radius, 0.13, 1e-9);
          EXPECT_GT(surfaceDistance(fixed, leg.center), leg.radius) << pair.id << " leg inside a wall";
        }
        const double distance = (walker.center(time) - Eigen::Vector2d(pose.x, pose.y)).norm();
        EXPECT_GE(distance, config.people_range_min) << pair.id;
        EXPECT_LE(distance, config.people_range_max) << pair.id;
        for (std::size_t j = 0; j < k; ++j) {
          const auto& other = time == ScanTime::kReference ? pair.scene.walkers[j].legs_reference
                                                           : pair.scene.walkers[j].legs_current;
          for (const Disc& a : legs)
            for (const Disc& b : other) EXPECT_GT((a.center - b.center).norm(), a.radius + b.radius) << pair.id;
        }
      }
    }
  }
}

TEST(PairGenerator, WalkersOccludeTheWalls) {
  for (const ScanPair& pair : generatePairs(noiseFree(), 30)) {
    if (pair.scene.walkers.empty()) continue;
    const PolarScan bare = castScan(pair.scene.staticPart(), pair.reference_pose, noiseFree().sensor);
    const Scene doors_only = [&] {
      Scene s = pair.scene.at(ScanTime::kReference);
      s.discs = pair.scene.pillars;
      return s;
    }();
    const PolarScan without_walkers = castScan(doors_only, pair.reference_pose, noiseFree().sensor);
    std::size_t occluded = 0;
    for (std::size_t i = 0; i < bare.ranges.size(); ++i) {
      const float behind = without_walkers.ranges[i], seen = pair.reference.ranges[i];
      occluded += (!std::isnan(seen) && (std::isnan(behind) || seen < behind - 0.05f)) ? 1 : 0;
    }
    EXPECT_GE(occluded, 2 * pair.scene.walkers.size()) << pair.id;
  }
}

TEST(PairGenerator, StaticScenesHaveNoMovers) {
  const std::vector<ScanPair> pairs = pairsOf(noiseFree(), SceneFamily::kStatic, 12);
  std::vector<bool> layouts(4, false);
  for (const ScanPair& pair : pairs) {
    EXPECT_EQ(pair.movers, 0) << pair.id;
    EXPECT_TRUE(pair.scene.walkers.empty()) << pair.id;
    for (const Door& door : pair.scene.doors) EXPECT_FALSE(door.moves()) << pair.id;
    expectSameScan(castScan(pair.scene.staticPart(), pair.current_pose, noiseFree().sensor), pair.current, pair.id);
    layouts[static_cast<int>(pair.layout)] = true;
  }
  EXPECT_EQ(std::count(layouts.begin(), layouts.end(), true), 4) << "static scenes use every geometry";
}

TEST(PairGenerator, OfficeDoorOpensOrClosesAndChangesTheScan) {
  for (const ScanPair& pair : pairsOf(noiseFree(), SceneFamily::kOffice, 15)) {
    ASSERT_EQ(pair.scene.doors.size(), 1u) << pair.id;
    const Door& door = pair.scene.doors.front();
    EXPECT_GT(std::abs(door.angle_current - door.angle_reference), 45.0 * M_PI / 180.0) << pair.id;
    EXPECT_NEAR((door.leaf(ScanTime::kCurrent).b - door.hinge).norm(), door.width, 1e-12);
    // The current scan with the door left as it was differs where the door moved.
    DynamicScene unchanged = pair.scene;
    unchanged.doors.front().angle_current = door.angle_reference;
    unchanged.walkers.clear();
    DynamicScene moved = pair.scene;
    moved.walkers.clear();
    const PolarScan before = castScan(unchanged.at(ScanTime::kCurrent), pair.current_pose, noiseFree().sensor);
    const PolarScan after = castScan(moved.at(ScanTime::kCurrent), pair.current_pose, noiseFree().sensor);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < before.ranges.size(); ++i)
      changed += (std::isnan(before.ranges[i]) != std::isnan(after.ranges[i]) ||
                  std::abs(before.ranges[i] - after.ranges[i]) > 0.1f) ? 1 : 0;
    EXPECT_GE(changed, 5u) << pair.id;
  }
}

TEST(PairGenerator, RejectsInvalidConfig) {
  PairGeneratorConfig config;
  config.families.clear();
  EXPECT_THROW(PairGenerator{config}, std::invalid_argument);
  config = PairGeneratorConfig();
  config.people_min = 4;
  config.people_max = 2;
  EXPECT_THROW(PairGenerator{config}, std::invalid_argument);
  config = PairGeneratorConfig();
  config.sensor.noise_sigma = -0.1;
  EXPECT_THROW(PairGenerator{config}, std::invalid_argument);
  config = PairGeneratorConfig();
  config.max_rotation = 2.0;
  EXPECT_THROW(PairGenerator{config}, std::invalid_argument);
}
