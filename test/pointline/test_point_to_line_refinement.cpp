// PL-ICP's lines of one scan, and the point-to-line refinement of a match as a pcl::Registration: precise
// from a close guess, the guess kept where the scans cannot tell poses apart, failures that say so.
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <pcl/point_types.h>
#include <pcl/registration/registration.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/pointline/point_to_line_refinement.h>
#include <polarscan/pointline/scan_lines.h>
#include <polarscan/pointline/scan_refinement.h>
#include <polarscan/simulation/ray_caster.h>

#include "../test_scenes.h"

namespace polarscan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
constexpr double kDeg = M_PI / 180.0;

using test::lRoom;

/** Two walls 2 m apart, 60 m long: with an 8 m sensor neither end is seen. */
simulation::Scene corridor() {
  simulation::Scene scene;
  scene.walls.push_back({{-30, -1}, {30, -1}});
  scene.walls.push_back({{-30, 1}, {30, 1}});
  return scene;
}

Cloud::Ptr scanAt(const simulation::Scene& scene, const Eigen::Vector3d& pose, unsigned seed) {
  simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_361, 0.01);
  sensor.range_max = 8.0;
  std::mt19937 rng(seed);
  auto cloud = std::make_shared<Cloud>();
  fromPolarScan(simulation::castScan(scene, {pose.x(), pose.y(), pose.z()}, sensor, &rng), *cloud);
  return cloud;
}

/** A matcher that returns a fixed pose, converged or not: what PSM does when it slides or fails. */
class FixedMatcher : public pcl::Registration<pcl::PointXYZ, pcl::PointXYZ, float> {
 public:
  FixedMatcher(const Eigen::Vector3d& pose, bool converged) : pose_(pose), converges_(converged) {
    reg_name_ = "FixedMatcher";
  }

 protected:
  void computeTransformation(Cloud& output, const Eigen::Matrix4f&) override {
    final_transformation_ = planarTransform(pose_);
    converged_ = converges_;
    output = *input_;
  }

 private:
  Eigen::Vector3d pose_;
  bool converges_;
};

Eigen::Vector3d align(pcl::Registration<pcl::PointXYZ, pcl::PointXYZ, float>& r, const Cloud::Ptr& target,
                      const Cloud::Ptr& source, const Eigen::Vector3d& guess) {
  r.setInputTarget(target);
  r.setInputSource(source);
  Cloud aligned;
  r.align(aligned, planarTransform(guess));
  return planarPose(r.getFinalTransformation());
}

TEST(ScanLines, TheLineRunsThroughTheNearestReturnAndItsNeighbourNotAcrossADepthJump) {
  // Beam order: a wall y = 2 (x from -1 to 0), a lone return 1.5 m nearer, the wall again (x from 0.1 to 1).
  std::vector<Eigen::Vector2d> returns;
  for (int i = 0; i <= 10; ++i) returns.emplace_back(-1.0 + 0.1 * i, 2.0);
  returns.emplace_back(0.05, 0.5);
  returns.emplace_back(std::nan(""), std::nan(""));
  for (int i = 1; i <= 10; ++i) returns.emplace_back(0.1 * i, 2.0);
  const ScanLines lines(returns);

  const auto wall = lines.line({-0.42, 2.03});
  ASSERT_TRUE(wall);
  EXPECT_NEAR(std::abs(wall->normal.y()), 1.0, 1e-9);
  EXPECT_NEAR(wall->normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(wall->centroid.y(), 2.0, 1e-12);
  // Its neighbours are 1.5 m away (a depth jump) or no return: no line, not the wall behind it.
  EXPECT_FALSE(lines.line({0.05, 0.52}));
  EXPECT_FALSE(lines.line({0.0, 3.0}));  // beyond search_radius of every return
  EXPECT_FALSE(lines.line({std::nan(""), 0.0}));
  EXPECT_FALSE(ScanLines({}).line({0.0, 2.0}));
  ScanLinesConfig bad;
  bad.search_radius = 0.0;
  EXPECT_THROW(ScanLines(returns, bad), std::invalid_argument);
}

TEST(PointToLineRefinement, ReachesTheTruthFromAGuessCentimetresOff) {
  const simulation::Scene room = lRoom();
  const Eigen::Vector3d truth(0.3, -0.2, 5.0 * kDeg);
  const Cloud::Ptr reference = scanAt(room, Eigen::Vector3d::Zero(), 1), current = scanAt(room, truth, 2);
  auto refine = std::make_shared<PointToLineRefinement<pcl::PointXYZ, pcl::PointXYZ>>();
  refine->setMatcher(nullptr);
  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ, float>::Ptr as_pcl = refine;  // swaps in for ICP
  const Eigen::Vector3d pose = align(*as_pcl, reference, current, truth + Eigen::Vector3d(0.05, -0.04, 1.5 * kDeg));
  ASSERT_TRUE(as_pcl->hasConverged()) << refine->getFailureMessage();
  EXPECT_LT((pose - truth).head<2>().norm(), 0.005);
  EXPECT_LT(std::abs(pose.z() - truth.z()), 0.1 * kDeg);
  EXPECT_TRUE(refine->startedFromGuess());
  EXPECT_TRUE(refine->getCovariance().allFinite());
  EXPECT_GT(refine->getCovariance()(0, 0), 0.0);
}

TEST(PointToLineRefinement, KeepsTheGuessWhereTheMatcherSlidAlongACorridor) {
  // The scans cannot tell poses along the axis apart: the match from a slid matcher lays the scan on the
  // walls as well as the guess does, and the guess (the odometry) must stand.
  const simulation::Scene hall = corridor();
  const Eigen::Vector3d truth(0.5, 0.1, 2.0 * kDeg);
  const Cloud::Ptr reference = scanAt(hall, Eigen::Vector3d::Zero(), 3), current = scanAt(hall, truth, 4);
  PointToLineRefinement<pcl::PointXYZ, pcl::PointXYZ> refine;
  refine.setMatcher(std::make_shared<FixedMatcher>(truth + Eigen::Vector3d(0.6, 0.0, 0.0), true));
  const Eigen::Vector3d pose = align(refine, reference, current, truth);
  ASSERT_TRUE(refine.hasConverged()) << refine.getFailureMessage();
  EXPECT_LT(std::abs(pose.x() - truth.x()), 0.02);
  EXPECT_LT(std::abs(pose.y() - truth.y()), 0.01);
  EXPECT_TRUE(refine.startedFromGuess());
  // Where the guess is the one off across the corridor, the match's refinement wins.
  refine.setMatcher(std::make_shared<FixedMatcher>(truth, true));
  const Eigen::Vector3d across = align(refine, reference, current, truth + Eigen::Vector3d(0.0, 0.4, 0.0));
  ASSERT_TRUE(refine.hasConverged());
  EXPECT_LT(std::abs(across.y() - truth.y()), 0.01);
  EXPECT_FALSE(refine.startedFromGuess());
}

/** Two walls y = +-1 with exact normals: a corridor nothing constrains along its axis. */
class CorridorLines : public LineField {
 public:
  std::optional<MapLine> line(const Eigen::Vector2d& p) const override {
    if (std::abs(std::abs(p.y()) - 1.0) > 0.1) return std::nullopt;
    return MapLine{{p.x(), p.y() > 0 ? 1.0 : -1.0}, {0.0, 1.0}, 100};
  }
};

TEST(PointToLineRefinement, CovarianceOfADegenerateCorridorIsPositiveDefiniteAndOpenAlongTheAxis) {
  // The equations are singular along the axis. The pose graph takes positive definite covariances only;
  // this one must also be wide along the axis and as tight across it as the walls' 5 mm scatter makes it.
  std::vector<Eigen::Vector2d> points;
  for (int i = -100; i <= 100; ++i)
    for (const double wall : {-1.0, 1.0}) points.emplace_back(0.05 * i, wall + (i % 2 ? 0.005 : -0.005));
  const Refinement r = refineScan(CorridorLines(), points, Eigen::Vector3d(0.0, 0.003, 0.0), RefinementConfig());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GE(r.degenerate_directions, 1u);
  ASSERT_TRUE(r.covariance.allFinite());
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(r.covariance).info(), Eigen::Success);
  EXPECT_GT(r.covariance(0, 0), 1e2 * r.covariance(1, 1));
  EXPECT_LT(std::sqrt(r.covariance(1, 1)), 0.005);
}

TEST(PointToLineRefinement, SaysWhyWhenNothingConvergesAndKeepsAConvergedMatch) {
  const simulation::Scene room = lRoom();
  const Cloud::Ptr reference = scanAt(room, Eigen::Vector3d::Zero(), 5);
  const Cloud::Ptr current = scanAt(room, Eigen::Vector3d(1.5, 1.0, 40.0 * kDeg), 6);
  PointToLineRefinement<pcl::PointXYZ, pcl::PointXYZ> refine;
  refine.setMatcher(std::make_shared<FixedMatcher>(Eigen::Vector3d(0.1, 0.0, 0.0), false));
  const Eigen::Vector3d pose = align(refine, reference, current, Eigen::Vector3d::Zero());
  EXPECT_FALSE(refine.hasConverged());
  EXPECT_NE(refine.getFailureMessage().find("FixedMatcher did not converge"), std::string::npos)
      << refine.getFailureMessage();
  EXPECT_NE(refine.getFailureMessage().find("refinement"), std::string::npos) << refine.getFailureMessage();
  EXPECT_TRUE(pose.allFinite());
  // A converged match whose refinements both fail stands, with the refinement's reason.
  refine.setMatcher(std::make_shared<FixedMatcher>(Eigen::Vector3d(0.1, 0.0, 0.0), true));
  const Eigen::Vector3d kept = align(refine, reference, current, Eigen::Vector3d::Zero());
  EXPECT_TRUE(refine.hasConverged());
  EXPECT_FALSE(refine.getRefinementMessage().empty());
  EXPECT_NEAR(kept.x(), 0.1, 1e-6);
  // A non-finite guess fails without running anything.
  const Eigen::Vector3d nan_pose = align(refine, reference, current, Eigen::Vector3d::Constant(std::nan("")));
  EXPECT_FALSE(refine.hasConverged());
  EXPECT_TRUE(nan_pose.allFinite());
}

}  // namespace
}  // namespace polarscan
