// ScanRestoration -> pcl::IterativeClosestPoint in one PCL pipeline (the only ICP instantiation here).
#include <gtest/gtest.h>

#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restoration.h>

#include "restoration_scenes.h"

namespace polarscan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A room; a person stands at different places in the two scans. */
simulation::Scene roomWithPeople(bool later) {
  simulation::Scene scene;
  const Eigen::Vector2d c[4] = {{-2.0, -3.0}, {6.0, -3.0}, {6.0, 3.0}, {-2.0, 3.0}};
  for (int k = 0; k < 4; ++k) scene.walls.push_back({c[k], c[(k + 1) % 4]});
  // The person hides only the far wall (the paper's assumption: one straight surface behind).
  test::addPerson(scene, 1.0, later ? 0.08 : 0.0);
  return scene;
}

TEST(ScanRestorationPipeline, FeedsIcpThroughPclPointers) {
  const simulation::Pose2 reference_pose;
  simulation::Pose2 current_pose;
  current_pose.x = 0.15;
  current_pose.y = -0.05;
  current_pose.theta = 0.04;
  const simulation::RangeSensor sensor;
  Cloud::Ptr reference(new Cloud), current(new Cloud);
  fromPolarScan(simulation::castScan(roomWithPeople(false), reference_pose, sensor), *reference);
  fromPolarScan(simulation::castScan(roomWithPeople(true), current_pose, sensor), *current);

  auto restoration = std::make_shared<ScanRestoration<pcl::PointXYZ>>();
  restoration->setInterpolation(Interpolation::kLinear);
  const pcl::Filter<pcl::PointXYZ>::Ptr filter = restoration;
  const auto restoreAndClean = [&](const Cloud::Ptr& in) {
    Cloud restored;
    filter->setInputCloud(in);
    filter->filter(restored);
    EXPECT_FALSE(restoration->getDiagnostics().runs.empty());  // the legs were targets

    Cloud::Ptr clean(new Cloud);
    pcl::Indices kept;
    pcl::removeNaNFromPointCloud(restored, *clean, kept);
    return clean;
  };
  const Cloud::Ptr target = restoreAndClean(reference);
  const Cloud::Ptr source = restoreAndClean(current);

  const pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr icp(
      new pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>);
  icp->setInputSource(source);
  icp->setInputTarget(target);
  icp->setMaximumIterations(100);
  icp->setMaxCorrespondenceDistance(0.5);
  icp->setTransformationEpsilon(1e-10);
  Cloud aligned;
  icp->align(aligned);
  ASSERT_TRUE(icp->hasConverged());
  const Eigen::Matrix4f t = icp->getFinalTransformation();
  const simulation::Pose2 truth = simulation::relativePose(reference_pose, current_pose);
  EXPECT_NEAR(t(0, 3), truth.x, 0.03);
  EXPECT_NEAR(t(1, 3), truth.y, 0.03);
  EXPECT_NEAR(std::atan2(t(1, 0), t(0, 0)), truth.theta, 0.01);
}

}  // namespace
}  // namespace polarscan
