// ScanRestoration -> PolarScanMatching in one PCL pipeline, on a room with people who move.
#include <gtest/gtest.h>

#include <iostream>

#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/registration/registration.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restoration.h>
#include <polarscan/registration/polar_scan_matching.h>

#include "restoration_scenes.h"

namespace polarscan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A room; three people walk sideways between the scans, each hiding the far wall. */
simulation::Scene roomWithWalkers(bool later, bool people = true) {
  simulation::Scene scene;
  const Eigen::Vector2d c[4] = {{-3.0, -3.0}, {5.0, -3.0}, {5.0, 3.5}, {-3.0, 3.5}};
  for (int k = 0; k < 4; ++k) scene.walls.push_back({c[k], c[(k + 1) % 4]});
  scene.walls.push_back({{-3.0, 1.0}, {-1.0, 1.0}});  // a cupboard on the left
  if (!people) return scene;
  const double shift = later ? 0.12 : 0.0;
  test::addPerson(scene, 1.0, 0.05 + shift);
  test::addPerson(scene, 0.9, -0.45 - shift);
  test::addPerson(scene, 1.1, 0.45 + shift);
  return scene;
}

struct Match {
  bool converged = false;
  double error = 0.0;  // translation error [m]
};

Match match(bool restore, bool people = true) {
  const simulation::Pose2 reference_pose;
  simulation::Pose2 current_pose;
  current_pose.x = 0.1;
  current_pose.y = 0.06;
  current_pose.theta = 0.03;
  const simulation::RangeSensor sensor;  // 181 beams over 180 deg
  Cloud::Ptr reference(new Cloud), current(new Cloud);
  fromPolarScan(simulation::castScan(roomWithWalkers(false, people), reference_pose, sensor), *reference);
  fromPolarScan(simulation::castScan(roomWithWalkers(true, people), current_pose, sensor), *current);

  auto restoration = std::make_shared<ScanRestoration<pcl::PointXYZ>>();
  if (!restore) restoration->setTargetSizeBounds(0.0, 0.0);  // Eq. (13) never holds: no size targets
  const pcl::Filter<pcl::PointXYZ>::Ptr filter = restoration;
  Cloud::Ptr target(new Cloud), source(new Cloud);
  filter->setInputCloud(reference);
  filter->filter(*target);
  if (restore && people) {
    EXPECT_FALSE(restoration->getDiagnostics().runs.empty());
  }
  filter->setInputCloud(current);
  filter->filter(*source);

  const pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr psm(new PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>);
  psm->setInputSource(source);
  psm->setInputTarget(target);
  Cloud aligned;
  psm->align(aligned);
  Match m;
  m.converged = psm->hasConverged();
  const Eigen::Matrix4f t = psm->getFinalTransformation();
  const simulation::Pose2 truth = simulation::relativePose(reference_pose, current_pose);
  m.error = std::hypot(t(0, 3) - truth.x, t(1, 3) - truth.y);
  return m;
}

TEST(ScanRestorationPipeline, FeedsPolarScanMatchingThroughPclPointers) {
  const Match restored = match(true);
  const Match raw = match(false);
  const Match empty_room = match(false, false);
  std::cout << "[ psm ] translation error with restoration " << restored.error * 100 << " cm, without "
            << raw.error * 100 << " cm, the room without people " << empty_room.error * 100 << " cm\n";
  // PSM's own accuracy in this room (empty_room) bounds what restoration can give back; the comparison
  // with the raw scans depends on the matcher and is reported, not asserted.
  ASSERT_TRUE(restored.converged);
  ASSERT_TRUE(empty_room.converged);
  EXPECT_LE(restored.error, empty_room.error + 0.03);
}

}  // namespace
}  // namespace polarscan
