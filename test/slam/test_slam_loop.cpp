// The whole system on a simulated loop: odometry beats the drifting wheel odometry, loop closures beat the
// odometry, and injected wrong closures leave the map and the trajectory within a bound.
#include <cmath>

#include <gtest/gtest.h>

#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/slam.h>
#include <polarscan/slam/trajectory_metrics.h>

#include "slam_scenes.h"

namespace polarscan {
namespace slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

const test::SimulatedRun& run() {
  static const test::SimulatedRun r = test::simulateLoop(2, 7);
  return r;
}

Slam runSlam(bool closures, std::size_t refinement_keyframes = OdometryConfig().refinement_keyframes) {
  SlamConfig config;
  config.loop_closures = closures;
  config.odometry.refinement_keyframes = refinement_keyframes;
  Slam slam(config);
  slam.setOrigin(run().truth.front());
  for (const auto& f : run().frames) slam.add(f);
  slam.finish();
  return slam;
}

std::vector<Pose2> wheelOdometry() {
  std::vector<Pose2> poses;
  for (const auto& f : run().frames) poses.push_back(*f.odometry);
  return poses;
}

/** \brief Share of occupied cells of `grid` that lie within 0.1 m of a wall of the scene. */
double mapAgreement(const std::vector<Keyframe>& keyframes) {
  std::vector<PolarScan> scans;
  std::vector<Pose2> poses;
  for (const auto& k : keyframes) {
    scans.push_back(k.scan);
    poses.push_back(k.pose);
  }
  OccupancyGrid grid;
  grid.build(scans, poses);
  const simulation::Scene scene = test::loopRoom();
  std::size_t occupied = 0, near = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.observed(x, y) || grid.probability(x, y) <= 0.65) continue;
      ++occupied;
      const Eigen::Vector2d p = grid.origin() + grid.resolution() * Eigen::Vector2d(x + 0.5, y + 0.5);
      double d = 1e9;
      for (const auto& w : scene.walls) {
        const Eigen::Vector2d ab = w.b - w.a;
        const double t = std::clamp((p - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        d = std::min(d, (w.a + t * ab - p).norm());
      }
      for (const auto& c : scene.discs) d = std::min(d, std::abs((p - c.center).norm() - c.radius));
      if (d < 0.1) ++near;
    }
  return occupied == 0 ? 0.0 : static_cast<double>(near) / static_cast<double>(occupied);
}

TEST(SlamLoop, OdometryBeatsWheelOdometryAndClosuresBeatOdometry) {
  const double wheel = absoluteTrajectoryError(wheelOdometry(), run().truth).rmse;
  const Slam odometry = runSlam(false);
  const double psm = absoluteTrajectoryError(odometry.trajectory(), run().truth).rmse;
  const Slam slam = runSlam(true);
  const double closed = absoluteTrajectoryError(slam.trajectory(), run().truth).rmse;
  EXPECT_GT(wheel, 0.3) << "the simulated wheel odometry drifts";
  EXPECT_LT(psm, 0.5 * wheel);
  EXPECT_GT(slam.closures().size(), 10u);
  EXPECT_LT(closed, 0.05);
  EXPECT_LT(closed, psm);
  // A scan in the corridor may fail as unobservable (PSM's singular_ratio) and keep the odometry: one in a
  // hundred at most.
  EXPECT_LE(slam.odometry().failedMatches(), slam.odometry().scans().size() / 100);
  EXPECT_GT(mapAgreement(slam.keyframes()), 0.95);
}

TEST(SlamLoop, RefinementAgainstTheLocalMapHalvesTheOdometryDrift) {
  // Measured (seeds 7, 8, 9): PSM alone 7.9, 8.2, 7.0 cm, refined 3.3, 3.1, 3.6 cm. SLAM, before the wide
  // basin: 1.2, 1.3, 0.65 cm without the refinement against 0.41, 0.57, 0.48 cm with it; with the wide basin
  // (seed 7) 0.47 cm without and 0.53 cm with it: the loop closes to half a centimetre either way.
  const Slam psm = runSlam(false, 0), refined = runSlam(false);
  const double alone = absoluteTrajectoryError(psm.trajectory(), run().truth).rmse;
  const double better = absoluteTrajectoryError(refined.trajectory(), run().truth).rmse;
  EXPECT_EQ(psm.odometry().refinedMatches(), 0u);
  EXPECT_GT(refined.odometry().refinedMatches(), 0.95 * static_cast<double>(run().frames.size()));
  EXPECT_LT(better, 0.6 * alone);
  const double closed_alone = absoluteTrajectoryError(runSlam(true, 0).trajectory(), run().truth).rmse;
  const double closed = absoluteTrajectoryError(runSlam(true).trajectory(), run().truth).rmse;
  EXPECT_LT(closed_alone, 0.01);
  EXPECT_LT(closed, 0.01);
  for (const Pose2& p : refined.trajectory()) ASSERT_TRUE(p.allFinite());
}

TEST(SlamLoop, WrongClosuresKeepMapAndTrajectoryBounded) {
  const Slam clean = runSlam(true);
  const double clean_ate = absoluteTrajectoryError(clean.trajectory(), run().truth).rmse;
  SlamConfig config;
  Slam slam(config);
  slam.setOrigin(run().truth.front());
  for (const auto& f : run().frames) slam.add(f);
  // Ten confident closures between keyframes far apart, each 1 m and 20 deg from the truth.
  const std::size_t n = slam.keyframes().size();
  ASSERT_GT(n, 40u);
  for (std::size_t i = 0; i < 10; ++i) {
    const std::size_t from = (i * 37) % (n / 2), to = n / 2 + (i * 53) % (n / 2);
    LoopClosure wrong;
    wrong.constraint.from = from;
    wrong.constraint.to = to;
    wrong.constraint.relative = between(slam.keyframes()[from].pose, slam.keyframes()[to].pose) + Pose2(1.0, 0.5, 20 * kDeg);
    wrong.constraint.covariance = Eigen::Vector3d(1e-4, 1e-4, 2e-5).asDiagonal();
    wrong.constraint.matched = true;
    slam.addClosure(wrong);
  }
  slam.finish();
  const double ate = absoluteTrajectoryError(slam.trajectory(), run().truth).rmse;
  EXPECT_LT(ate, clean_ate + 0.05) << "clean " << clean_ate;
  EXPECT_GT(mapAgreement(slam.keyframes()), 0.9);
  // The relative poses a relation metric checks stay as good as well.
  EXPECT_LT(relativePoseError(slam.trajectory(), run().truth, 10).mean_translation, 0.03);
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
