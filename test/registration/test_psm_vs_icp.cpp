// PSM and PCL's ICP through the same pcl::Registration pointer agree on the meaning of the result.
// The only translation unit that instantiates pcl::IterativeClosestPoint (slow to compile).
#include <gtest/gtest.h>

#include <pcl/filters/filter.h>
#include <pcl/registration/icp.h>

#include <polarscan/registration/polar_scan_matching.h>

#include "psm_scenes.h"

using namespace polarscan;
using namespace polarscan::test;

TEST(PsmVsIcp, SameConventionThroughTheRegistrationInterface) {
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using Registration = pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>;
  const simulation::RangeSensor sensor;
  const Pose2 reference{0, 0, 0}, current{0.15, -0.1, deg(4)};
  const Pose2 truth = simulation::relativePose(reference, current);
  Cloud::Ptr target = scanCloud(room(), reference, sensor), source = scanCloud(room(), current, sensor);
  Cloud::Ptr dense_target(new Cloud), dense_source(new Cloud);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(*target, *dense_target, kept);
  pcl::removeNaNFromPointCloud(*source, *dense_source, kept);

  std::vector<Registration::Ptr> methods{Registration::Ptr(new PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>),
                                         Registration::Ptr(new pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>)};
  methods[1]->setMaximumIterations(100);
  std::vector<Eigen::Matrix4f> results;
  for (const Registration::Ptr& method : methods) {
    method->setInputTarget(dense_target);  // NaN-free clouds, as ICP needs
    method->setInputSource(dense_source);
    Cloud aligned;
    method->align(aligned, poseMatrix({0.05, 0.0, 0.0}));
    ASSERT_TRUE(method->hasConverged()) << method->getClassName();
    const Pose2 e = matrixPose(method->getFinalTransformation());
    // Both map the source (current scan) into the target (reference) frame: the current sensor's pose.
    // Held to 2 cm / 0.5 deg, what point-to-point ICP can reach on 1 deg beams in a room: its pairs
    // are the nearest points, up to half a beam gap apart (at 5 m, 4.4 cm / 2), a bias that does not
    // cancel on the unevenly seen walls; PSM does better (5 mm / 0.1 deg in test_psm_matching.cpp).
    EXPECT_NEAR(e.x, truth.x, 0.02) << method->getClassName();
    EXPECT_NEAR(e.y, truth.y, 0.02) << method->getClassName();
    EXPECT_NEAR(e.theta, truth.theta, deg(0.5)) << method->getClassName();
    results.push_back(method->getFinalTransformation());
  }
  EXPECT_LT((results[0].block<3, 1>(0, 3) - results[1].block<3, 1>(0, 3)).norm(), 0.02);
  const Eigen::Matrix3f rotation_difference = results[0].block<3, 3>(0, 0) - results[1].block<3, 3>(0, 0);
  EXPECT_LT(rotation_difference.norm(), 0.01);
}
