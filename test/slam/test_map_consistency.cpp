// Map consistency (a trajectory measure that needs no ground truth) and the trajectory a chain of
// relations stands for.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <polarscan/simulation/ray_caster.h>
#include <polarscan/slam/map_consistency.h>
#include <polarscan/slam/scan_deskew.h>
#include <polarscan/slam/trajectory_metrics.h>

#include "slam_scenes.h"

namespace polarscan {
namespace slam {
namespace {

TEST(MapConsistency, TruePosesLayTheScansTighterThanPerturbedOnes) {
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_361, 0.005);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<Pose2> truth, perturbed;
  for (int i = 0; i < 20; ++i) {
    const Pose2 p(-5.5 + 0.2 * i, -3.0, 0.03 * i);
    truth.push_back(p);
    perturbed.push_back(p + Pose2(0.02 * noise(rng), 0.02 * noise(rng), 0.005 * noise(rng)));
    points.push_back(deskewedPoints(simulation::castScan(test::loopRoom(), {p.x(), p.y(), p.z()}, sensor, &rng),
                                    Pose2::Zero(), ScanTiming(), 20.0));
  }
  const MapConsistency good = mapConsistency(points, truth), bad = mapConsistency(points, perturbed);
  EXPECT_EQ(good.scans, 14u) << "20 scans less 3 on each side";
  EXPECT_GT(good.matched, good.returns * 8 / 10);
  EXPECT_LT(good.mean_distance, 0.006) << "about the range noise";
  EXPECT_GT(bad.mean_distance, 1.5 * good.mean_distance);
  // The refinement against the others' map leaves true poses nearly where they are and moves poses that are
  // 2 cm off by about that much (the control for the shift eval --consistency reports on real data).
  EXPECT_GE(good.refined, good.scans - 1);
  EXPECT_GE(bad.refined, bad.scans / 2);
  EXPECT_LT(good.mean_shift_translation, 0.004);
  EXPECT_GT(bad.mean_shift_translation, 0.01);
  EXPECT_GT(bad.mean_shift_translation, 3.0 * good.mean_shift_translation);
  EXPECT_THROW(mapConsistency(points, std::vector<Pose2>(3)), std::invalid_argument);
  ConsistencyConfig none;
  none.neighbours = 0;
  EXPECT_THROW(mapConsistency(points, truth, none), std::invalid_argument);
}

TEST(ChainRelations, PlacesEveryTimeOfAChainAndSkipsFarRelations) {
  const std::vector<Pose2> poses{{0.0, 0.0, 0.0}, {0.3, 0.0, 0.1}, {0.6, 0.05, 0.3}, {0.8, 0.2, 0.6}};
  std::vector<io::Relation> relations;
  const auto relate = [&](std::size_t a, std::size_t b, double t_a, double t_b) {
    const Pose2 z = between(poses[a], poses[b]);
    io::Relation r;
    r.t1 = t_a;
    r.t2 = t_b;
    r.x = z.x();
    r.y = z.y();
    r.yaw = z.z();
    relations.push_back(r);
  };
  relate(1, 2, 11.0, 12.0);  // out of order, and one reversed: 3 -> 2
  relate(0, 1, 10.0, 11.0);
  relate(3, 2, 13.0, 12.0);
  io::Relation far;  // beyond max_gap: not used (it would contradict the chain)
  far.t1 = 10.0;
  far.t2 = 13.0;
  far.x = 5.0;
  relations.push_back(far);
  const Trajectory t = chainRelations(relations);
  ASSERT_EQ(t.times.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(t.times[i], 10.0 + static_cast<double>(i));
    EXPECT_LT((t.poses[i] - poses[i]).norm(), 1e-12) << i;
  }
  EXPECT_THROW(chainRelations({far}), std::invalid_argument);
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
