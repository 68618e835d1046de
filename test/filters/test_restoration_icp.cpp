// ScanRestoration -> pcl::IterativeClosestPoint in one PCL pipeline (the only ICP instantiation here).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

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

/** The ICP pose error of the pair, with or without restoring each scan first (translation [m], rotation [rad]). */
Eigen::Vector2d icpError(bool restore) {
  const simulation::Pose2 reference_pose;
  const simulation::Pose2 current_pose{0.15, -0.05, 0.04};
  const simulation::RangeSensor sensor;
  Cloud::Ptr reference(new Cloud), current(new Cloud);
  fromPolarScan(simulation::castScan(roomWithPeople(false), reference_pose, sensor), *reference);
  fromPolarScan(simulation::castScan(roomWithPeople(true), current_pose, sensor), *current);

  auto restoration = std::make_shared<ScanRestoration<pcl::PointXYZ>>();
  restoration->setInterpolation(Interpolation::kLinear);
  if (!restore) restoration->setTargetSizeBounds(0.0, 0.0);  // Eq. (13) never holds: no size targets
  const pcl::Filter<pcl::PointXYZ>::Ptr filter = restoration;
  const auto restoreAndClean = [&](const Cloud::Ptr& in) {
    Cloud restored;
    filter->setInputCloud(in);
    filter->filter(restored);
    EXPECT_EQ(restoration->getDiagnostics().runs.empty(), !restore);  // the legs were targets
    Cloud::Ptr clean(new Cloud);
    pcl::Indices kept;
    pcl::removeNaNFromPointCloud(restored, *clean, kept);  // PCL's ICP asserts on NaN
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
  EXPECT_TRUE(icp->hasConverged());
  const Eigen::Matrix4f t = icp->getFinalTransformation();
  const simulation::Pose2 truth = simulation::relativePose(reference_pose, current_pose);
  return {std::hypot(t(0, 3) - truth.x, t(1, 3) - truth.y),
          std::abs(std::atan2(t(1, 0), t(0, 0)) - truth.theta)};
}

TEST(ScanRestorationPipeline, FeedsIcpThroughPclPointersAndHelpsIt) {
  const Eigen::Vector2d restored = icpError(true);
  const Eigen::Vector2d raw = icpError(false);
  std::cout << "[ icp ] error with restoration " << restored[0] * 100 << " cm / " << restored[1] * 180 / M_PI
            << " deg, without " << raw[0] * 100 << " cm / " << raw[1] * 180 / M_PI << " deg\n";
  // ICP pairs the person's legs with each other across the scans and is pulled along their step
  // (0.08 rad, 8 cm at 1 m); with the legs restored onto the wall it is not. What is left is ICP's own
  // point-to-point error on 1 deg beams, the same in both.
  EXPECT_LT(restored[0], raw[0]);
  EXPECT_LE(restored[1], raw[1]);
}

}  // namespace
}  // namespace polarscan
