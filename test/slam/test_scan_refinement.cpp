// The precise alignment stage: local map lines, point-to-line refinement against a map of several noisy
// scans, its failures, and deskewing of an interlaced scan taken while turning.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <polarscan/simulation/ray_caster.h>
#include <polarscan/pointline/local_map.h>
#include <polarscan/slam/scan_deskew.h>
#include <polarscan/pointline/scan_refinement.h>

#include "slam_scenes.h"

namespace polarscan {
namespace slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<Eigen::Vector2d> pointsOf(const PolarScan& scan) { return deskewedPoints(scan, Pose2::Zero(), ScanTiming(), 20.0); }

PolarScan castAt(const Pose2& p, std::mt19937& rng, double noise = 0.01) {
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_361, noise);
  return simulation::castScan(test::loopRoom(), {p.x(), p.y(), p.z()}, sensor, &rng);
}

TEST(LocalMap, FitsTheLineOfNoisyPointsAndNoneAtACornerOrWhereEmpty) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<Eigen::Vector2d> wall, corner;
  for (int i = 0; i < 200; ++i) wall.emplace_back(0.01 * i - 1.0, 2.0 + noise(rng));  // y = 2 from x = -1 to 1
  for (int i = 0; i < 40; ++i) {
    corner.emplace_back(5.0 + 0.005 * i, 5.0);  // an L: two arms of 0.2 m meeting at (5, 5)
    corner.emplace_back(5.0, 5.0 + 0.005 * i);
  }
  LocalMap map;
  map.insert(wall, Pose2::Zero());
  map.insert(corner, Pose2::Zero());
  EXPECT_EQ(map.pointCount(), 280u);
  const std::optional<MapLine> line = map.line({0.3, 2.03});
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(std::abs(line->normal.y()), 1.0, 1e-2);
  EXPECT_NEAR(line->centroid.y(), 2.0, 3e-3);
  EXPECT_FALSE(map.line({5.02, 5.02}).has_value()) << "a corner is no line";
  EXPECT_FALSE(map.line({-3.0, -3.0}).has_value()) << "no points there";
  EXPECT_THROW(LocalMap(LocalMapConfig{0.0, 3, 0.3}), std::invalid_argument);
}

TEST(ScanRefinement, AMapOfNoisyScansPullsAPerturbedPoseBackToTheTruth) {
  // Ten scans of the room with 1 cm range noise along a path; the last one starts 4 cm and 0.8 deg off.
  std::mt19937 rng(2);
  std::vector<Pose2> truth;
  for (int i = 0; i < 10; ++i) truth.emplace_back(-5.0 + 0.15 * i, -3.2 + 0.01 * i, 0.02 * i);
  LocalMap map;
  for (int i = 0; i < 9; ++i) map.insert(pointsOf(castAt(truth[i], rng)), between(truth[8], truth[i]));
  const Pose2 exact = between(truth[8], truth[9]);
  const std::vector<Eigen::Vector2d> scan = pointsOf(castAt(truth[9], rng));
  double before = 0.0, after = 0.0, after_rotation = 0.0;
  const std::vector<Pose2> offsets{{0.04, 0.0, 0.8 * kDeg}, {-0.03, 0.03, -0.5 * kDeg}, {0.0, -0.04, 0.3 * kDeg}};
  for (const Pose2& offset : offsets) {
    const Pose2 start = compose(exact, offset);
    const Refinement r = refineScan(map, scan, start);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_TRUE(r.message.empty());
    EXPECT_TRUE(r.pose.allFinite() && r.covariance.allFinite());
    EXPECT_GT(r.inliers, scan.size() / 2);
    before += between(exact, start).head<2>().norm();
    after += between(exact, r.pose).head<2>().norm();
    after_rotation += std::abs(wrapAngle(r.pose.z() - exact.z()));
  }
  const double n = static_cast<double>(offsets.size());
  EXPECT_LT(after / n, 0.004) << "mean translation error after refinement [m]";
  EXPECT_LT(after_rotation / n, 0.1 * kDeg);
  EXPECT_LT(after, 0.15 * before);
}

TEST(ScanRefinement, AWrongStartFailsWithAReasonAndNeverANanPose) {
  std::mt19937 rng(3);
  const Pose2 p(-4.0, -3.0, 0.1);
  LocalMap map;
  map.insert(pointsOf(castAt(p, rng)), Pose2::Zero());
  const std::vector<Eigen::Vector2d> scan = pointsOf(castAt(p, rng));
  const Pose2 wrong(0.6, -0.4, 8.0 * kDeg);  // far beyond what PSM leaves
  const Refinement r = refineScan(map, scan, wrong);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.pose, wrong) << "a failure keeps the start";

  const Refinement empty = refineScan(LocalMap(), scan, Pose2::Zero());
  EXPECT_FALSE(empty.converged);
  EXPECT_NE(empty.message.find("near a line"), std::string::npos) << empty.message;
  const Refinement no_returns = refineScan(map, {}, Pose2::Zero());
  EXPECT_FALSE(no_returns.converged);
  EXPECT_FALSE(no_returns.message.empty());
  const Refinement nan_start = refineScan(map, scan, Pose2(NAN, 0.0, 0.0));
  EXPECT_FALSE(nan_start.converged);
  EXPECT_NE(nan_start.message.find("not finite"), std::string::npos);
  RefinementConfig bad;
  bad.loss_scale = -1.0;
  EXPECT_THROW(refineScan(map, scan, Pose2::Zero(), bad), std::invalid_argument);
}

TEST(ScanRefinement, ACorridorKeepsItsStartAlongTheAxis) {
  // Two parallel walls and nothing else: the position along them is unobservable.
  std::vector<Eigen::Vector2d> walls;
  for (int i = 0; i < 400; ++i) {
    walls.emplace_back(-4.0 + 0.02 * i, 1.0);
    walls.emplace_back(-4.0 + 0.02 * i, -1.0);
  }
  LocalMap map;
  map.insert(walls, Pose2::Zero());
  // The scan sees the same walls from 3 cm left of the map's origin; it starts 0.2 m along and 2 cm across.
  std::vector<Eigen::Vector2d> scan;
  for (const Eigen::Vector2d& w : walls)
    if (std::abs(w.x()) < 3.0) scan.emplace_back(w.x(), w.y() - 0.03);
  const Pose2 start(0.2, 0.05, 0.0);
  const Refinement r = refineScan(map, scan, start);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GE(r.degenerate_directions, 1u);
  EXPECT_NEAR(r.pose.x(), 0.2, 1e-3) << "kept along the corridor";
  EXPECT_NEAR(r.pose.y(), 0.03, 2e-3) << "corrected across it";
  EXPECT_NEAR(r.pose.z(), 0.0, 1e-3);

  // With a motion prior, the degenerate direction takes the prior's value: a match that slid 0.2 m along
  // the corridor comes back to the prior's place along it.
  const Pose2 prior(0.01, 0.0, 0.0);
  const Refinement with_prior = refineScan(map, scan, start, prior);
  ASSERT_TRUE(with_prior.converged) << with_prior.message;
  EXPECT_NEAR(with_prior.pose.x(), 0.01, 1e-3) << "the prior's place along the corridor";
  EXPECT_NEAR(with_prior.pose.y(), 0.03, 2e-3);
}

TEST(ScanDeskew, AnInterlacedScanTakenWhileTurningAlignsOnceDeskewed) {
  // A SICK LMS200 at 0.5 deg: the odd beams 13.3 ms after the even ones, while turning at 1 rad/s and driving
  // at 1 m/s. Each half is cast from the sensor's pose at its time; the scan's pose is the middle's.
  ScanTiming timing;
  timing.interlace_delay = 0.0133;
  const Pose2 velocity(1.0, 0.0, 1.0);
  const Pose2 middle(-4.0, -3.0, 0.3);
  std::mt19937 rng(4);
  const PolarScan early = castAt(compose(middle, -0.5 * timing.interlace_delay * velocity), rng, 0.0);
  const PolarScan late = castAt(compose(middle, 0.5 * timing.interlace_delay * velocity), rng, 0.0);
  PolarScan scan = early;
  for (std::size_t i = 1; i < scan.ranges.size(); i += 2) scan.ranges[i] = late.ranges[i];
  // How far the odd returns lie from the lines of the even ones, deskewed or not.
  const auto misalignment = [&](const Pose2& v) {
    std::vector<Eigen::Vector2d> even, odd;
    const std::vector<Eigen::Vector2d> all = deskewedPoints(scan, v, timing, 20.0);
    std::size_t k = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!std::isfinite(scan.ranges[i])) continue;
      (i % 2 ? odd : even).push_back(all[k++]);
    }
    LocalMap map;
    map.insert(even, Pose2::Zero());
    const Refinement r = refineScan(map, odd, Pose2::Zero());
    EXPECT_TRUE(r.converged) << r.message;
    return std::abs(r.pose.z());
  };
  const double raw = misalignment(Pose2::Zero()), deskewed = misalignment(velocity);
  EXPECT_NEAR(raw, timing.interlace_delay * velocity.z(), 0.2 * kDeg) << "the odd beams turned by omega * delay";
  EXPECT_LT(deskewed, 0.2 * raw);
  EXPECT_NEAR(timing.beamTime(0, 361), -0.5 * timing.interlace_delay, 1e-12);
  EXPECT_NEAR(timing.beamTime(1, 361), 0.5 * timing.interlace_delay, 1e-12);
  EXPECT_THROW(ScanTiming({-1.0, 0.0}).validate(), std::invalid_argument);
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
