#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <pcl/point_types.h>
#include <pcl/registration/registration.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/correlative/correlative_scan_matcher.h>
#include <polarscan/correlative/correlative_scan_matching.h>
#include <polarscan/simulation/ray_caster.h>

#include "../test_scenes.h"

namespace polarscan {
namespace {

using test::lRoom;

std::vector<Eigen::Vector2d> returns(const simulation::Scene& scene, const simulation::Pose2& pose, unsigned seed) {
  simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
  sensor.range_max = 30.0;
  std::mt19937 rng(seed);
  const PolarScan scan = simulation::castScan(scene, pose, sensor, &rng);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    if (std::isfinite(scan.ranges[i]))
      points.emplace_back(scan.ranges[i] * std::cos(scan.geometry.bearing(i)), scan.ranges[i] * std::sin(scan.geometry.bearing(i)));
  return points;
}

TEST(CorrelativeScanMatcher, FindsAPoseFarOutsideALocalMatchersBasin) {
  const simulation::Scene scene = lRoom();
  CorrelativeScanMatcher matcher;
  matcher.setReference({{returns(scene, {0.0, 0.0, 0.0}, 1), Eigen::Vector3d::Zero()}});
  // 1.5 m and 25 deg from the guess: PSM and ICP converge from about 0.5 m.
  const simulation::Pose2 truth{1.2, -0.9, 25.0 * M_PI / 180.0};
  SearchWindow window;
  window.x = window.y = 2.0;
  window.theta = 35.0 * M_PI / 180.0;
  const CorrelativeMatch m = matcher.match(returns(scene, truth, 2), Eigen::Vector3d::Zero(), window);
  ASSERT_TRUE(m.converged) << m.message;
  EXPECT_LT(std::hypot(m.pose.x() - truth.x, m.pose.y() - truth.y), 0.1);  // two cells
  EXPECT_LT(std::abs(m.pose.z() - truth.theta), 1.0 * M_PI / 180.0);
  EXPECT_GT(m.score, 0.5);
}

TEST(CorrelativeScanMatcher, BranchAndBoundFindsTheExhaustiveOptimum) {
  // Depth 1 scores every pose of the window; deeper pyramids must reach the same best pose and score.
  const simulation::Scene scene = lRoom();
  const std::vector<PlacedScan> reference{{returns(scene, {0.0, 0.0, 0.0}, 3), Eigen::Vector3d::Zero()},
                                          {returns(scene, {0.5, 1.0, 0.3}, 4), Eigen::Vector3d(0.5, 1.0, 0.3)}};
  const std::vector<Eigen::Vector2d> current = returns(scene, {0.4, 0.3, -0.1}, 5);
  SearchWindow window;
  window.x = 0.8;
  window.y = 0.6;
  window.theta = 0.2;
  CorrelativeMatcherConfig config;
  config.translation_penalty = 0.05;  // the bounds must hold with the penalty too
  config.rotation_penalty = 0.05;
  config.depth = 1;
  CorrelativeScanMatcher exhaustive(config);
  exhaustive.setReference(reference);
  const CorrelativeMatch all = exhaustive.match(current, Eigen::Vector3d::Zero(), window);
  ASSERT_TRUE(all.converged) << all.message;
  for (int depth : {3, 6}) {
    config.depth = depth;
    CorrelativeScanMatcher bb(config);
    bb.setReference(reference);
    const CorrelativeMatch m = bb.match(current, Eigen::Vector3d::Zero(), window);
    ASSERT_TRUE(m.converged) << m.message;
    EXPECT_DOUBLE_EQ(m.score, all.score) << "depth " << depth;
    EXPECT_LT((m.pose - all.pose).norm(), 1e-9) << "depth " << depth;
    EXPECT_LT(m.evaluated, all.evaluated / 4) << "depth " << depth << " pruned nothing";
  }
}

TEST(CorrelativeScanMatcher, SaysWhyItFailed) {
  const simulation::Scene scene = lRoom();
  const std::vector<Eigen::Vector2d> scan = returns(scene, {0.0, 0.0, 0.0}, 6);
  CorrelativeMatcherConfig config;
  CorrelativeScanMatcher matcher(config);
  CorrelativeMatch m = matcher.match(scan, Eigen::Vector3d::Zero(), SearchWindow());
  EXPECT_FALSE(m.converged);
  EXPECT_NE(m.message.find("without a reference"), std::string::npos) << m.message;

  matcher.setReference({{scan, Eigen::Vector3d::Zero()}});
  m = matcher.match(scan, Eigen::Vector3d(NAN, 0.0, 0.0), SearchWindow());
  EXPECT_FALSE(m.converged);
  EXPECT_TRUE(m.pose.allFinite());
  EXPECT_NE(m.message.find("non-finite guess"), std::string::npos) << m.message;

  // The scan placed far outside the grid: nothing scores min_score.
  m = matcher.match(scan, Eigen::Vector3d(100.0, 0.0, 0.0), SearchWindow());
  EXPECT_FALSE(m.converged);
  EXPECT_EQ(m.pose, Eigen::Vector3d(100.0, 0.0, 0.0));
  EXPECT_NE(m.message.find("no pose within the window"), std::string::npos) << m.message;

  EXPECT_FALSE(matcher.match({}, Eigen::Vector3d::Zero(), SearchWindow()).converged);
  config.depth = 0;
  EXPECT_THROW(CorrelativeScanMatcher{config}, std::invalid_argument);
}

pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(const std::vector<Eigen::Vector2d>& points) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector2d& p : points) c->push_back(pcl::PointXYZ(p.x(), p.y(), 0.0f));
  return c;
}

TEST(CorrelativeScanMatching, IsARegistrationWhosePsmRefinementStartsFarFromTheGuess) {
  const simulation::Scene scene = lRoom();
  const simulation::Pose2 truth{1.2, -0.9, 25.0 * M_PI / 180.0};
  auto wide = std::make_shared<CorrelativeScanMatching<pcl::PointXYZ, pcl::PointXYZ>>();
  SearchWindow window;
  window.x = window.y = 2.0;
  window.theta = 35.0 * M_PI / 180.0;
  wide->setSearchWindow(window);
  const pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr registration = wide;  // where ICP goes
  registration->setInputTarget(cloud(returns(scene, {0.0, 0.0, 0.0}, 7)));
  registration->setInputSource(cloud(returns(scene, truth, 8)));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  registration->align(aligned);
  ASSERT_TRUE(registration->hasConverged()) << wide->getFailureMessage();
  const Eigen::Vector3d pose = planarPose(registration->getFinalTransformation());
  EXPECT_LT(std::hypot(pose.x() - truth.x, pose.y() - truth.y), 0.02) << wide->getRefinementMessage();
  EXPECT_LT(std::abs(pose.z() - truth.theta), 0.3 * M_PI / 180.0);
  EXPECT_TRUE(wide->getCorrelativeMatch().converged);
  // Without a refinement the pose is the search's, to a cell.
  wide->setRefinement(nullptr);
  registration->align(aligned);
  ASSERT_TRUE(registration->hasConverged());
  EXPECT_LT(std::hypot(planarPose(registration->getFinalTransformation()).x() - truth.x,
                       planarPose(registration->getFinalTransformation()).y() - truth.y), 0.1);
}

}  // namespace
}  // namespace polarscan
