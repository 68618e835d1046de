#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/evaluation/metrics.h>
#include <polarscan/simulation/ray_caster.h>

namespace polarscan {
namespace evaluation {
namespace {

using simulation::Disc;
using simulation::Pose2;
using simulation::WallSegment;

/** A 8 m x 5 m room with a recess and two pillars: every direction is constrained. */
simulation::Scene room() {
  simulation::Scene scene;
  const std::vector<Eigen::Vector2d> corners{{-3, -2}, {5, -2}, {5, 3}, {1, 3}, {1, 2.4}, {0, 2.4}, {0, 3}, {-3, 3}};
  for (std::size_t i = 0; i < corners.size(); ++i)
    scene.walls.push_back(WallSegment{corners[i], corners[(i + 1) % corners.size()]});
  scene.discs.push_back(Disc{{2.5, 1.0}, 0.15});
  scene.discs.push_back(Disc{{3.0, -1.0}, 0.2});
  return scene;
}

ScanCloud cast(const simulation::Scene& scene, const Pose2& pose) {
  ScanCloud cloud;
  fromPolarScan(simulation::castScan(scene, pose, simulation::RangeSensor()), cloud);
  return cloud;
}


class RunnerOnStaticRoom : public ::testing::TestWithParam<const char*> {};

TEST_P(RunnerOnStaticRoom, RecoversASmallMotion) {
  const Pose2 a{0.0, 0.0, 0.0};
  const Pose2 b{0.12, -0.05, 3.0 * M_PI / 180.0};
  const auto scene = room();
  const ScanCloud reference = cast(scene, a), current = cast(scene, b);
  const Pose2 t = simulation::relativePose(a, b);
  MethodRunner runner(parseMethod(GetParam()));
  const MatchOutcome out = runner.match(reference, current, Eigen::Vector3d::Zero());
  ASSERT_TRUE(out.converged) << out.reason;
  EXPECT_TRUE(out.reason.empty());
  const PoseError e = poseError(out.pose, {t.x, t.y, t.theta});
  // Every method, ICP and NDT included, must count as a success of the evaluation: 5 cm and 1 deg.
  EXPECT_LT(e.translation, 0.05) << GetParam() << " pose " << out.pose.transpose();
  EXPECT_LT(e.rotation, 1.0 * M_PI / 180.0) << GetParam() << " pose " << out.pose.transpose();
  EXPECT_GT(out.iterations, 0);
  // Restoration time: the paper's restoration of both scans, or the detection (and removal) of +moved.
  if (runner.getMethod().restore || runner.getMethod().targets == TargetSource::kMoved)
    EXPECT_GT(out.restore_us, 0.0);
  else
    EXPECT_EQ(out.restore_us, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, RunnerOnStaticRoom,
                         ::testing::Values("psm", "psm+linear", "psm+cartesian", "icp", "icp2d", "ndt2d",
                                           "icp+linear", "psm+moved", "psm+linear+moved"));

TEST(MethodRunner, GuessIsUsed) {
  // A motion too large for ICP from zero succeeds from a guess near the truth.
  const Pose2 a{0.0, 0.0, 0.0};
  const Pose2 b{0.9, 0.3, 25.0 * M_PI / 180.0};
  const auto scene = room();
  const Pose2 t = simulation::relativePose(a, b);
  MethodRunner runner(parseMethod("icp2d"));
  const MatchOutcome out =
      runner.match(cast(scene, a), cast(scene, b), Eigen::Vector3d(t.x + 0.05, t.y - 0.05, t.theta + 0.03));
  ASSERT_TRUE(out.converged) << out.reason;
  EXPECT_LT(poseError(out.pose, {t.x, t.y, t.theta}).translation, 0.05);
}

TEST(MethodRunner, EmptyScanFailsWithReasonAndFinitePose) {
  ScanCloud empty;
  ScanCloud nan_only;
  nan_only.points.assign(181, pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(),
                                            std::numeric_limits<float>::quiet_NaN(),
                                            std::numeric_limits<float>::quiet_NaN()));
  nan_only.width = 181;
  nan_only.height = 1;
  nan_only.is_dense = false;
  const ScanCloud good = cast(room(), Pose2{});
  for (const char* method : {"psm", "icp", "icp2d", "ndt2d", "psm+linear"}) {
    MethodRunner runner(parseMethod(method));
    for (const ScanCloud* bad : {&empty, &nan_only}) {
      const MatchOutcome out = runner.match(good, *bad, Eigen::Vector3d(0.1, 0.2, 0.3));
      EXPECT_FALSE(out.converged) << method;
      EXPECT_FALSE(out.reason.empty()) << method;
      EXPECT_TRUE(out.pose.allFinite()) << method;
    }
  }
}

TEST(MethodRunner, ReturnsKilometresAwayDoNotBreakAnyMatcher) {
  // Fuzz finding: a finite point 1e30 m away overflowed PCL's float kd-tree distances; ICP's estimate went
  // NaN and Debian's PCL aborted on its assert. Such returns are no returns now, for every matcher.
  const ScanCloud reference = cast(room(), Pose2{});
  ScanCloud current = cast(room(), Pose2{0.1, 0.05, 0.02});
  for (std::size_t i : {10u, 90u, 150u}) current[i] = pcl::PointXYZ(1e30f, -1e30f, 0.0f);
  for (const char* method : {"psm", "icp", "icp2d", "ndt2d", "icp+moved"}) {
    MethodRunner runner(parseMethod(method));
    const MatchOutcome out = runner.match(reference, current, Eigen::Vector3d::Zero());
    EXPECT_TRUE(out.pose.allFinite()) << method;
    EXPECT_EQ(out.converged, out.reason.empty()) << method << ": " << out.reason;
    if (std::string(method) != "ndt2d") {  // NDT 2D's coarse default grid is not this test's subject
      EXPECT_TRUE(out.converged) << method << ": " << out.reason;
      EXPECT_NEAR(out.pose.x(), 0.1, 0.03) << method;
    }
  }
}

TEST(MethodRunner, NonFiniteGuessFailsWithoutNaNPose) {
  const ScanCloud good = cast(room(), Pose2{});
  MethodRunner runner(parseMethod("icp"));
  const MatchOutcome out = runner.match(good, good, Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_FALSE(out.converged);
  EXPECT_FALSE(out.reason.empty());
  EXPECT_TRUE(out.pose.allFinite());
  // Fuzz finding: a guess 1e12 m away made PCL's NDT 2D cast its grid cell to int (undefined behaviour).
  for (const char* method : {"ndt2d", "icp", "psm"}) {
    MethodRunner far(parseMethod(method));
    const MatchOutcome o = far.match(good, good, Eigen::Vector3d(1e12, 0.0, 0.0));
    EXPECT_FALSE(o.converged) << method;
    EXPECT_NE(o.reason.find("farther than 10 km"), std::string::npos) << method << ": " << o.reason;
    EXPECT_TRUE(o.pose.allFinite()) << method;
  }
}

TEST(MethodRunner, Ndt2dWhoseEstimateTurnsNaNFailsWithItsReason) {
  // Fuzz finding: NDT 2D's Newton step went NaN on a hostile pair, and PCL then cast the NaN grid cell of
  // each transformed point to int (undefined behaviour). Five reference points on one spot, at coordinates
  // float sums hold exactly, give a cell of exactly zero covariance, which PCL inverts as it is: the score
  // of the current scan's pillar points in that cell, and the Newton step, are NaN.
  ScanCloud reference = cast(room(), Pose2{});
  for (std::size_t i = 100; i < 105; ++i) reference[i] = pcl::PointXYZ(2.5f, 0.5f, 0.0f);
  const ScanCloud current = cast(room(), Pose2{0.05, 0.0, 0.0});
  MethodRunner runner(parseMethod("ndt2d"));
  const MatchOutcome out = runner.match(reference, current, Eigen::Vector3d::Zero());
  EXPECT_FALSE(out.converged);
  EXPECT_NE(out.reason.find("NDT 2D diverged"), std::string::npos) << out.reason;
  EXPECT_TRUE(out.pose.allFinite()) << out.pose.transpose();
}

TEST(PoseMatrix, RoundTrip) {
  const Eigen::Vector3d pose(0.3, -1.2, 2.5);
  EXPECT_TRUE(planarPose(planarTransform(pose)).isApprox(pose, 1e-6));
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
