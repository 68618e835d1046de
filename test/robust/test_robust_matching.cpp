// RobustScanMatching as a pcl::Registration: in front of PSM and of PCL's ICP, on hand-made crowds (issue 7).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/robust_scan_matching.h>
#include <polarscan/simulation/ray_caster.h>

#include "robust_scenes.h"

namespace polarscan {
namespace {

using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;
using simulation::Pose2;
using simulation::Scene;

/** A 14 m x 10 m hall with four round pillars. */
Scene hall() {
  Scene s;
  s.walls.push_back({{-3.0, -5.0}, {11.0, -5.0}});
  s.walls.push_back({{11.0, -5.0}, {11.0, 5.0}});
  s.walls.push_back({{11.0, 5.0}, {-3.0, 5.0}});
  s.walls.push_back({{-3.0, 5.0}, {-3.0, -5.0}});
  for (double x : {3.0, 7.0})
    for (double y : {-2.0, 2.0}) s.discs.push_back({{x, y}, 0.25});
  return s;
}

/** A crowd of `people` walkers between 1 and 4 m in front of the sensor, each moving `step` [m] between the
  * scans in its own direction (seeded). */
void addCrowd(Scene& reference, Scene& current, int people, double step, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> range(1.2, 4.0), bearing(-1.2, 1.2), heading(-M_PI, M_PI);
  for (int k = 0; k < people; ++k) {
    const double r = range(rng), b = bearing(rng), h = heading(rng);
    const Eigen::Vector2d at = r * Eigen::Vector2d(std::cos(b), std::sin(b));
    test::addPerson(reference, at);
    test::addPerson(current, at + step * Eigen::Vector2d(std::cos(h), std::sin(h)));
  }
}

Cloud::Ptr cloudOf(const PolarScan& scan) {
  auto cloud = std::make_shared<Cloud>();
  fromPolarScan(scan, *cloud);
  return cloud;
}

struct Pair {
  Cloud::Ptr reference, current;
  Eigen::Vector3d truth;
};

/** A crowded hall at two moments, 1 cm range noise, 181 beams over 180 deg up to 30 m. */
Pair crowdedHall(int people, unsigned seed) {
  Scene ref_scene = hall(), cur_scene = hall();
  addCrowd(ref_scene, cur_scene, people, 0.8, seed);
  simulation::RangeSensor sensor;
  sensor.range_max = 30.0;
  sensor.noise_sigma = 0.01;
  std::mt19937 rng(seed);
  const Pose2 ref_pose{0.0, 0.0, 0.0}, cur_pose{0.25, -0.15, 6.0 * test::kDeg};
  const Pose2 truth = simulation::relativePose(ref_pose, cur_pose);
  return {cloudOf(simulation::castScan(ref_scene, ref_pose, sensor, &rng)),
          cloudOf(simulation::castScan(cur_scene, cur_pose, sensor, &rng)), Eigen::Vector3d(truth.x, truth.y, truth.theta)};
}

double translationError(const Eigen::Matrix4f& t, const Eigen::Vector3d& truth) {
  return (planarPose(t).head<2>() - truth.head<2>()).norm();
}
double rotationError(const Eigen::Matrix4f& t, const Eigen::Vector3d& truth) {
  return std::abs(std::remainder(planarPose(t).z() - truth.z(), 2.0 * M_PI));
}

/** Aligns through the pcl::Registration interface from a zero guess. */
Eigen::Matrix4f align(pcl::Registration<Point, Point>& registration, const Pair& pair) {
  registration.setInputTarget(pair.reference);
  registration.setInputSource(pair.current);
  Cloud aligned;
  registration.align(aligned, Eigen::Matrix4f::Identity());
  return registration.getFinalTransformation();
}

// Success as in the evaluation: 5 cm and 1 deg.
constexpr double kSuccessTranslation = 0.05;
constexpr double kSuccessRotation = 1.0 * test::kDeg;

TEST(RobustScanMatching, PsmRecoversOnACrowdAndThePipelineRemovesTheWalkers) {
  const Pair pair = crowdedHall(12, 7);
  // PSM alone, robust re-weighting on (the default): the crowd does not capture it.
  PolarScanMatching<Point, Point> psm;
  const Eigen::Matrix4f psm_pose = align(psm, pair);
  ASSERT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  EXPECT_LT(translationError(psm_pose, pair.truth), kSuccessTranslation);
  EXPECT_LT(rotationError(psm_pose, pair.truth), kSuccessRotation);

  RobustScanMatching<Point, Point> robust;
  const Eigen::Matrix4f robust_pose = align(robust, pair);
  ASSERT_TRUE(robust.hasConverged()) << robust.getFailureMessage();
  EXPECT_LT(translationError(robust_pose, pair.truth), kSuccessTranslation);
  EXPECT_LT(rotationError(robust_pose, pair.truth), kSuccessRotation);
  EXPECT_GE(robust.getRematchCount(), 1);
  // 12 walkers that moved 0.8 m: each scan holds moved legs, and the cleaned clouds drop them.
  EXPECT_GE(robust.getTargetMovedReturns().targets.size(), 6u);
  EXPECT_GE(robust.getSourceMovedReturns().targets.size(), 6u);
  std::size_t finite = 0;
  for (const Point& p : robust.getCleanedTarget().points) finite += std::isfinite(p.x);
  std::size_t before = 0;
  for (const Point& p : pair.reference->points) before += std::isfinite(p.x);
  EXPECT_EQ(before - finite, robust.getTargetMovedReturns().target_beam_count);
}

TEST(RobustScanMatching, ReferenceWeightingIsCapturedByTheSameCrowd) {
  // The reference's fixed weights C = 0.49 m^2 (robust_scale_factor 0) on the same crowd: the property
  // the default fixes. If this ever succeeds, the crowd test above no longer shows anything.
  const Pair pair = crowdedHall(12, 7);
  PolarScanMatching<Point, Point> reference;
  PsmConfig config;
  config.matching.robust_scale_factor = 0.0;
  config.matching.repeat_orientation_search = true;
  reference.setConfig(config);
  const Eigen::Matrix4f pose = align(reference, pair);
  EXPECT_TRUE(!reference.hasConverged() || translationError(pose, pair.truth) > kSuccessTranslation ||
              rotationError(pose, pair.truth) > kSuccessRotation);
}

TEST(RobustScanMatching, StaticPairsAreLeftToTheFirstMatch) {
  simulation::RangeSensor sensor;
  sensor.range_max = 30.0;
  const Pose2 cur_pose{0.2, 0.1, -4.0 * test::kDeg};
  const Pair pair{cloudOf(simulation::castScan(hall(), Pose2{}, sensor)), cloudOf(simulation::castScan(hall(), cur_pose, sensor)),
                  Eigen::Vector3d(cur_pose.x, cur_pose.y, cur_pose.theta)};
  PolarScanMatching<Point, Point> psm;
  RobustScanMatching<Point, Point> robust;
  const Eigen::Matrix4f psm_pose = align(psm, pair);
  const Eigen::Matrix4f robust_pose = align(robust, pair);
  ASSERT_TRUE(robust.hasConverged());
  EXPECT_EQ(robust.getRematchCount(), 0);
  EXPECT_TRUE(robust.getTargetMovedReturns().targets.empty());
  EXPECT_TRUE(robust_pose.isApprox(psm_pose)) << robust_pose << "\n" << psm_pose;
}

TEST(RobustScanMatching, GoesWherePclIcpGoesAndRunsIcpInside) {
  const Pair pair = crowdedHall(8, 3);
  auto icp = std::make_shared<pcl::IterativeClosestPoint<Point, Point>>();
  icp->setMaxCorrespondenceDistance(0.5);
  icp->setMaximumIterations(50);
  icp->setTransformationEpsilon(1e-8);
  auto robust_icp = std::make_shared<RobustScanMatching<Point, Point>>();
  robust_icp->setMatcher(icp);
  // Swappable through the base pointer; ICP inside sees NaN-free clouds (PCL's asserts would abort).
  pcl::Registration<Point, Point>::Ptr registration = robust_icp;
  const Eigen::Matrix4f pose = align(*registration, pair);
  ASSERT_TRUE(registration->hasConverged()) << robust_icp->getFailureMessage();
  EXPECT_GE(robust_icp->getRematchCount(), 1);
  // ICP from a zero guess 0.3 m / 6 deg away: the pipeline ends within the evaluation's second success
  // ring (10 cm / 2 deg), where point-to-point ICP on 1 deg beams in a crowded hall lands; the first ring
  // is PSM's (the test above).
  EXPECT_LT(translationError(pose, pair.truth), 0.1);
  EXPECT_LT(rotationError(pose, pair.truth), 2.0 * test::kDeg);
}

TEST(RobustScanMatching, RestoreHandlingPutsTheWallBackBehindTheLegs) {
  Scene room = test::roomScene(), with_person = test::roomScene();
  test::addPerson(with_person, {3.0, 0.5});
  simulation::RangeSensor sensor;
  sensor.range_max = 30.0;
  const Pose2 cur_pose{0.2, -0.1, 3.0 * test::kDeg};
  const Pair pair{cloudOf(simulation::castScan(with_person, Pose2{}, sensor)), cloudOf(simulation::castScan(room, cur_pose, sensor)),
                  Eigen::Vector3d(cur_pose.x, cur_pose.y, cur_pose.theta)};
  RobustScanMatching<Point, Point> robust;
  robust.setTargetHandling(MovedTargetHandling::kRestore);
  robust.setInterpolation(Interpolation::kCartesian);
  align(robust, pair);
  ASSERT_TRUE(robust.hasConverged()) << robust.getFailureMessage();
  ASSERT_FALSE(robust.getTargetMovedReturns().targets.empty());
  // Restored beams lie on the back wall x = 8 m, which the legs hid (Cartesian chord between wall points).
  const PolarScan empty = simulation::castScan(room, Pose2{}, sensor);
  for (const RestorationTarget& t : robust.getTargetMovedReturns().targets)
    for (std::size_t i = t.first; i <= t.last; ++i) {
      const Point& p = robust.getCleanedTarget().points[i];
      ASSERT_TRUE(std::isfinite(p.x)) << "beam " << i << " was removed, not restored";
      // Float rounding: half an ulp of a coordinate below 16 m, 9.5e-7 m, four of them ~ 4e-6 m.
      EXPECT_NEAR(std::hypot(p.x, p.y), empty.ranges[i], 4e-6) << "beam " << i;
    }
}

TEST(RobustScanMatching, FailuresSayWhy) {
  RobustScanMatching<Point, Point> robust;
  const Pair pair = crowdedHall(2, 1);
  robust.setInputTarget(pair.reference);
  robust.setInputSource(pair.current);
  Cloud aligned;
  Eigen::Matrix4f nan_guess = Eigen::Matrix4f::Identity();
  nan_guess(0, 3) = NAN;
  robust.align(aligned, nan_guess);
  EXPECT_FALSE(robust.hasConverged());
  EXPECT_NE(robust.getFailureMessage().find("guess"), std::string::npos) << robust.getFailureMessage();
  EXPECT_TRUE(robust.getFinalTransformation().allFinite());

  auto few = std::make_shared<Cloud>();
  few->push_back(Point(1.0f, 0.0f, 0.0f));
  few->push_back(Point(1.0f, 0.1f, 0.0f));
  robust.setInputSource(few);
  robust.align(aligned, Eigen::Matrix4f::Identity());
  EXPECT_FALSE(robust.hasConverged());
  EXPECT_NE(robust.getFailureMessage().find("source cloud"), std::string::npos) << robust.getFailureMessage();
  EXPECT_TRUE(robust.getFinalTransformation().allFinite());

  robust.setInputSource(pair.current);
  RobustMatchingConfig config;
  config.max_rounds = 0;
  robust.setConfig(config);
  robust.align(aligned, Eigen::Matrix4f::Identity());
  EXPECT_FALSE(robust.hasConverged());
  EXPECT_NE(robust.getFailureMessage().find("max_rounds"), std::string::npos) << robust.getFailureMessage();
}

}  // namespace
}  // namespace polarscan
