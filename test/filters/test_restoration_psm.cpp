// ScanRestoration -> PolarScanMatching in one PCL pipeline, on a room with people who move.
#include <gtest/gtest.h>

#include <cmath>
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
  double error = 0.0;      ///< translation error [m]
  Cloud restored_current;  ///< the current scan as PSM saw it
};

const simulation::Pose2 kReferencePose;
const simulation::Pose2 kCurrentPose{0.1, 0.06, 0.03};
const simulation::RangeSensor kSensor;  // 181 beams over 180 deg

Match match(bool restore, bool people = true) {
  Cloud::Ptr reference(new Cloud), current(new Cloud);
  fromPolarScan(simulation::castScan(roomWithWalkers(false, people), kReferencePose, kSensor), *reference);
  fromPolarScan(simulation::castScan(roomWithWalkers(true, people), kCurrentPose, kSensor), *current);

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
  const simulation::Pose2 truth = simulation::relativePose(kReferencePose, kCurrentPose);
  m.error = std::hypot(t(0, 3) - truth.x, t(1, 3) - truth.y);
  m.restored_current = *source;
  return m;
}

TEST(ScanRestorationPipeline, FeedsPolarScanMatchingThroughPclPointersAndHelpsIt) {
  const Match restored = match(true);
  const Match raw = match(false);
  const Match empty_room = match(false, false);
  std::cout << "[ psm ] translation error with restoration " << restored.error * 100 << " cm, without "
            << raw.error * 100 << " cm, the room without people " << empty_room.error * 100 << " cm\n";
  ASSERT_TRUE(restored.converged);
  ASSERT_TRUE(raw.converged);
  ASSERT_TRUE(empty_room.converged);
  // The claim of the paper (Section 4.1): restoring what the walkers hid brings PSM closer to the truth.
  EXPECT_LT(restored.error, raw.error);
  // The middle walker hides only the straight far wall: there the restored scan is the empty room's, to
  // float rounding (a coordinate below 8 m to half an ulp, 4.8e-7 m, four of them ~ 2e-6 m). The two
  // others hide the room's corners, which every interpolation but a centred nearest one cuts (see
  // docs/restoration.md), so the rest of the error above the empty room's is theirs.
  Cloud empty;
  fromPolarScan(simulation::castScan(roomWithWalkers(true, false), kCurrentPose, kSensor), empty);
  simulation::Scene middle;
  test::addPerson(middle, 1.0, 0.05 + 0.12);
  const PolarScan middle_scan = simulation::castScan(middle, kCurrentPose, kSensor);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < empty.size(); ++i) {
    if (!std::isfinite(middle_scan.ranges[i])) continue;
    ++checked;
    EXPECT_NEAR(restored.restored_current[i].x, empty[i].x, 2e-6) << "beam " << i;
    EXPECT_NEAR(restored.restored_current[i].y, empty[i].y, 2e-6) << "beam " << i;
  }
  EXPECT_GE(checked, 5u);
}

}  // namespace
}  // namespace polarscan
