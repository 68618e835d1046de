// Thread-safety rule of the matchers (polar_scan_matching.h, robust_scan_matching.h): one matcher per
// thread; matchers in different threads may share the same (const) target cloud. Run under
// ThreadSanitizer by scripts/sanitize.sh; in any build the results must equal the sequential ones.
#include <thread>

#include <gtest/gtest.h>

#include <pcl/point_types.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/robust_scan_matching.h>

#include "robust_scenes.h"

namespace polarscan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr scanAt(const simulation::Scene& scene, const simulation::Pose2& pose) {
  Cloud::Ptr cloud(new Cloud);
  fromPolarScan(simulation::castScan(scene, pose, simulation::RangeSensor{}), *cloud);
  return cloud;
}

/** One matcher of type M aligning `source` on the shared `target`; returns the final transformation. */
template <typename Matcher>
Eigen::Matrix4f align(const Cloud::ConstPtr& target, const Cloud::ConstPtr& source, bool& converged) {
  Matcher matcher;
  matcher.setInputTarget(target);
  matcher.setInputSource(source);
  Cloud aligned;
  matcher.align(aligned);
  converged = matcher.hasConverged();
  return matcher.getFinalTransformation();
}

template <typename Matcher>
void expectTwoThreadsMatchAsOne() {
  simulation::Scene scene = test::roomScene();
  test::addPerson(scene, Eigen::Vector2d(3.0, 1.0));
  const Cloud::ConstPtr target = scanAt(scene, {0.0, 0.0, 0.0});
  const Cloud::ConstPtr sources[2] = {scanAt(scene, {0.2, 0.1, 0.05}), scanAt(scene, {-0.15, 0.05, -0.04})};
  Eigen::Matrix4f sequential[2], parallel[2];
  bool converged[2] = {false, false}, parallel_converged[2] = {false, false};
  for (int k = 0; k < 2; ++k) sequential[k] = align<Matcher>(target, sources[k], converged[k]);
  std::thread threads[2];
  for (int k = 0; k < 2; ++k)
    threads[k] = std::thread([&, k] { parallel[k] = align<Matcher>(target, sources[k], parallel_converged[k]); });
  for (auto& t : threads) t.join();
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(converged[k]) << k;
    EXPECT_EQ(parallel_converged[k], converged[k]) << k;
    EXPECT_TRUE(parallel[k] == sequential[k]) << k << ":\n" << parallel[k] << "\nvs\n" << sequential[k];
  }
  const Eigen::Vector3d pose = planarPose(sequential[0]);
  EXPECT_NEAR(pose.x(), 0.2, 0.02);  // and the match is right
  EXPECT_NEAR(pose.z(), 0.05, 0.01);
}

TEST(ConcurrentMatching, PsmMatchersInTwoThreadsShareOneTarget) {
  expectTwoThreadsMatchAsOne<PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>>();
}

TEST(ConcurrentMatching, RobustMatchersInTwoThreadsShareOneTarget) {
  expectTwoThreadsMatchAsOne<RobustScanMatching<pcl::PointXYZ, pcl::PointXYZ>>();
}

}  // namespace
}  // namespace polarscan
