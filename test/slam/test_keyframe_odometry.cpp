// The keyframe odometry's choice between a match and the motion priors: a match that both the log's odometry
// and constant velocity contradict is outvoted, a match that contradicts only a stalled odometry stands.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <polarscan/slam/keyframe_odometry.h>

#include "slam_scenes.h"

namespace polarscan {
namespace slam {
namespace {

constexpr std::size_t kScans = 30;

/** \brief A straight drive along the loop room's lower corridor at 0.1 m per scan, odometry = truth. */
std::vector<ScanFrame> corridorDrive(std::vector<Pose2>* truth) {
  const simulation::Scene scene = test::loopRoom();
  const auto sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
  std::mt19937 rng(3);
  std::vector<ScanFrame> frames;
  for (std::size_t i = 0; i < kScans; ++i) {
    const Pose2 p(-6.0 + 0.1 * static_cast<double>(i), -3.25, 0.0);
    ScanFrame f;
    f.timestamp = 0.1 * static_cast<double>(i);
    f.scan = simulation::castScan(scene, {p.x(), p.y(), p.z()}, sensor, &rng);
    f.odometry = p;
    frames.push_back(f);
    truth->push_back(p);
  }
  return frames;
}

KeyframeOdometry track(const std::vector<ScanFrame>& frames, const Pose2& origin, double outlier_gate) {
  OdometryConfig config;
  config.match_outlier_gate = outlier_gate;
  KeyframeOdometry odometry(config);
  odometry.setOrigin(origin);
  for (const ScanFrame& f : frames) odometry.add(f);
  return odometry;
}

TEST(KeyframeOdometry, MatchContradictedByOdometryAndConstantVelocityIsOutvoted) {
  // From scan 10 on the sensor sees the same scan again (everything it sees moves with it, like a crowd
  // walking beside the robot), while the odometry goes on: every match says "no motion".
  std::vector<Pose2> truth;
  std::vector<ScanFrame> frames = corridorDrive(&truth);
  for (std::size_t i = 11; i < kScans; ++i) frames[i].scan = frames[10].scan;
  const KeyframeOdometry voted = track(frames, truth.front(), OdometryConfig().match_outlier_gate);
  const KeyframeOdometry trusting = track(frames, truth.front(), std::numeric_limits<double>::infinity());
  const auto error = [&truth](const KeyframeOdometry& o) { return (o.trajectory().back() - truth.back()).head<2>().norm(); };
  EXPECT_GE(voted.outvotedMatches(), kScans - 12) << "every frozen scan's match is outvoted";
  EXPECT_LT(error(voted), 0.05) << "the odometry stands where the matches are outvoted";
  EXPECT_EQ(trusting.outvotedMatches(), 0u);
  EXPECT_GT(error(trusting), 1.5) << "without the vote the frozen matches stop the trajectory";
}

TEST(KeyframeOdometry, MatchContradictingOnlyAStalledOdometryStands) {
  // The odometry repeats scan 10's pose for five scans, then catches up: the matches agree with constant
  // velocity, so they stand.
  std::vector<Pose2> truth;
  std::vector<ScanFrame> frames = corridorDrive(&truth);
  for (std::size_t i = 11; i <= 15; ++i) frames[i].odometry = truth[10];
  const KeyframeOdometry o = track(frames, truth.front(), OdometryConfig().match_outlier_gate);
  EXPECT_EQ(o.outvotedMatches(), 0u);
  EXPECT_EQ(o.failedMatches(), 0u);
  for (std::size_t i = 11; i <= 15; ++i)
    EXPECT_LT((o.scanPose(i) - truth[i]).head<2>().norm(), 0.02) << "scan " << i << " during the stall";
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
