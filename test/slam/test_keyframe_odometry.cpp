// The keyframe odometry's choice between a match and the motion priors: a match that both the log's odometry
// and constant velocity contradict is outvoted, a match that contradicts only a stalled odometry stands; and
// where the timestamps repeat or step back, constant velocity counts in scans.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <polarscan/slam/keyframe_odometry.h>
#include <polarscan/slam/timestamps.h>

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

/** \brief The odometry of `frames` from `origin` with `config`. */
KeyframeOdometry trackWith(const OdometryConfig& config, const std::vector<ScanFrame>& frames, const Pose2& origin) {
  KeyframeOdometry odometry(config);
  odometry.setOrigin(origin);
  for (const ScanFrame& f : frames) odometry.add(f);
  return odometry;
}

KeyframeOdometry track(const std::vector<ScanFrame>& frames, const Pose2& origin, double outlier_gate) {
  OdometryConfig config;
  config.match_outlier_gate = outlier_gate;
  return trackWith(config, frames, origin);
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

/** \brief The scanner on one spot of the loop room's lower corridor, one scan per heading of `headings`, 0.1 s
  * apart, 1 cm range noise, no odometry; `truth` gets the poses. */
std::vector<ScanFrame> turnOnTheSpot(const std::vector<double>& headings, unsigned seed, std::vector<Pose2>* truth) {
  const simulation::Scene scene = test::loopRoom();
  const auto sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
  std::mt19937 rng(seed);
  std::vector<ScanFrame> frames;
  for (std::size_t i = 0; i < headings.size(); ++i) {
    const Pose2 p(-5.0, -3.25, headings[i]);
    ScanFrame f;
    f.timestamp = 0.1 * static_cast<double>(i);
    f.scan = simulation::castScan(scene, {p.x(), p.y(), p.z()}, sensor, &rng);
    frames.push_back(f);
    truth->push_back(p);
  }
  return frames;
}

double headingError(const KeyframeOdometry& o, const std::vector<Pose2>& truth) {
  return std::abs(wrapAngle(o.trajectory().back().z() - truth.back().z()));
}

TEST(KeyframeOdometry, WithoutOdometryATurnBeyondEveryWindowIsFoundByTheLostTrackWindow) {
  // No odometry: the scanner stands still, turns 0.8 rad (46 deg) on the spot in one step, then stands again.
  // Constant velocity and standing still both predict no motion for the turn, and 46 deg is beyond PSM's
  // motion bound (20 deg) and the wide basin's widest window (45 deg): only the lost-track search finds it.
  std::vector<Pose2> truth;
  const std::vector<ScanFrame> frames = turnOnTheSpot({0.0, 0.0, 0.0, 0.8, 0.8, 0.8}, 5, &truth);
  const auto finalHeadingError = [&](double lost_window_rotation) {
    OdometryConfig config;
    config.wide_basin.lost_window_rotation = lost_window_rotation;
    return headingError(trackWith(config, frames, truth.front()), truth);
  };
  EXPECT_LT(finalHeadingError(OdometryConfig().wide_basin.lost_window_rotation), 1.0 * M_PI / 180.0);
  EXPECT_GT(finalHeadingError(1.0 * M_PI / 180.0), 20.0 * M_PI / 180.0) << "a narrow lost-track window misses it";
}

/** \brief The scanner turns on the spot, 0.06 rad per scan for 13 scans; after the first scan only every sixth
  * beam returns, too few bearings for PSM (it needs 40 in common), so every match fails, while the wide basin
  * still finds the 31 returns on the map. No odometry. */
std::vector<ScanFrame> sparseTurn(std::vector<Pose2>* truth) {
  std::vector<double> headings;
  for (std::size_t i = 0; i < 13; ++i) headings.push_back(0.06 * static_cast<double>(i));
  std::vector<ScanFrame> frames = turnOnTheSpot(headings, 7, truth);
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (std::size_t b = 0; b < frames[i].scan.ranges.size(); ++b)
      if (b % 6 != 0) frames[i].scan.ranges[b] = std::numeric_limits<float>::quiet_NaN();
  return frames;
}

/** \brief `frames` (sparseTurn's) tracked with and without WideBasinConfig::map_fallback: without it PSM's
  * failures leave the heading more than 10 deg off (`left_because` says what stands instead); with it the map
  * places the scans and the scanner ends within 1 deg and 5 cm. */
void expectThePlacementTracksTheSparseTurn(const std::vector<ScanFrame>& frames, const std::vector<Pose2>& truth,
                                           const char* left_because) {
  OdometryConfig config;
  const KeyframeOdometry placed = trackWith(config, frames, truth.front());
  config.wide_basin.map_fallback = false;
  const KeyframeOdometry left = trackWith(config, frames, truth.front());
  EXPECT_EQ(left.placedOnMap(), 0u);
  EXPECT_GE(left.failedMatches(), 10u) << "PSM cannot match the sparse scans";
  EXPECT_GT(headingError(left, truth), 10.0 * M_PI / 180.0) << left_because;
  EXPECT_GE(placed.placedOnMap(), 10u);
  EXPECT_LT(headingError(placed, truth), 1.0 * M_PI / 180.0);
  EXPECT_LT((placed.trajectory().back() - truth.back()).head<2>().norm(), 0.05);
}

TEST(KeyframeOdometry, ScansPsmCannotMatchArePlacedOnTheMap) {
  // The wheels slip: the odometry says 1.6 times the turn (the Radish freiburg-campus log).
  std::vector<Pose2> truth;
  std::vector<ScanFrame> frames = sparseTurn(&truth);
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i].odometry = Pose2(truth[i].x(), truth[i].y(), 1.6 * truth[i].z());
  expectThePlacementTracksTheSparseTurn(frames, truth, "the slipping odometry stands");
}

TEST(KeyframeOdometry, WithoutOdometryScansPsmCannotMatchArePlacedWhereTheLocalMapRefinesThem) {
  // No odometry: constant velocity and standing still are the priors, and the map's best pose over their
  // windows and the lost-track window is placed where the point-to-line refinement confirms it (the Radish
  // orebro log: a spin on the spot, then a corridor where PSM finds the translation unobservable).
  std::vector<Pose2> truth;
  const std::vector<ScanFrame> frames = sparseTurn(&truth);
  expectThePlacementTracksTheSparseTurn(frames, truth, "the priors stand");
}

TEST(KeyframeOdometry, MapPlacementParametersOutOfRangeAreRefusedByName) {
  const auto message = [](void (*spoil)(WideBasinConfig&)) {
    OdometryConfig config;
    spoil(config.wide_basin);
    try {
      KeyframeOdometry odometry(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([](WideBasinConfig& w) { w.fallback_min_score = 1.5; }).find("fallback_min_score"), std::string::npos);
  EXPECT_NE(message([](WideBasinConfig& w) { w.fallback_sigma_translation = std::nan(""); }).find("fallback_sigma_translation"),
            std::string::npos);
  EXPECT_NE(message([](WideBasinConfig& w) { w.fallback_sigma_rotation = -1.0; }).find("fallback_sigma_rotation"),
            std::string::npos);
  EXPECT_NE(message([](WideBasinConfig& w) { w.lost_window_translation = 0.0; }).find("lost_window_translation"),
            std::string::npos);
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

/** \brief A drive along the lower corridor without odometry, speeding up from 0.25 to 0.7 m per scan, with
  * the timestamps `time(i)`: only constant velocity predicts each scan. */
std::vector<ScanFrame> acceleratingDrive(double (*time)(std::size_t), std::vector<Pose2>* truth) {
  const simulation::Scene scene = test::loopRoom();
  const auto sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
  std::mt19937 rng(5);
  std::vector<ScanFrame> frames;
  double x = -6.0;
  for (std::size_t i = 0; i < 20; ++i) {
    x += i == 0 ? 0.0 : std::min(0.2 + 0.05 * static_cast<double>(i), 0.7);
    const Pose2 p(x, -3.25, 0.0);
    ScanFrame f;
    f.timestamp = time(i);
    f.scan = simulation::castScan(scene, {p.x(), p.y(), p.z()}, sensor, &rng);
    frames.push_back(f);
    truth->push_back(p);
  }
  return frames;
}

/** \brief Tracks `frames` from the first true pose; the error of the last scan [m]. */
double finalError(const std::vector<ScanFrame>& frames, const std::vector<Pose2>& truth, KeyframeOdometry* odometry) {
  odometry->setOrigin(truth.front());
  for (const ScanFrame& f : frames) odometry->add(f);
  return (odometry->trajectory().back() - truth.back()).head<2>().norm();
}

TEST(KeyframeOdometry, RepeatedTimestampsFallBackToScanOrder) {
  // Printed with too few digits, four scans share each timestamp (0.25 s apart, 1 s resolution). Timed by
  // them, the step after each new timestamp is 0 s: constant velocity predicts no motion, the 0.65 m step
  // at scan 9 exceeds the 0.5 m a match may correct, and the trajectory stalls.
  std::vector<Pose2> truth;
  const auto frames = acceleratingDrive([](std::size_t i) { return std::floor(static_cast<double>(i) / 4.0); }, &truth);
  KeyframeOdometry odometry;
  EXPECT_LT(finalError(frames, truth, &odometry), 0.1);
  EXPECT_FALSE(odometry.timestampsUsed());
  EXPECT_EQ(odometry.failedMatches(), 0u);
}

TEST(KeyframeOdometry, TimestampsThatStepBackFallBackToScanOrder) {
  // 0.25 s apart, but the clock steps back 5 s at scan 8 and jumps 1000 s ahead at scan 14 (as a log's
  // timestamps do that wrap around): timed by it, constant velocity would triple the motion at the jump.
  std::vector<Pose2> truth;
  const auto frames = acceleratingDrive(
      [](std::size_t i) { return 0.25 * static_cast<double>(i) - (i >= 8 ? 5.0 : 0.0) + (i >= 14 ? 1000.0 : 0.0); }, &truth);
  KeyframeOdometry odometry;
  EXPECT_LT(finalError(frames, truth, &odometry), 0.1);
  EXPECT_FALSE(odometry.timestampsUsed());
  OdometryConfig untimed;
  untimed.use_timestamps = false;
  KeyframeOdometry ordered(untimed);
  finalError(frames, truth, &ordered);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_TRUE(ordered.scanPose(i).isApprox(odometry.scanPose(i), 1e-9)) << "scan " << i << ": scan order from the start";
}

TEST(Timestamps, RepeatedDecreasingAndNonFiniteAreCounted) {
  const TimestampCheck c = checkTimestamps({1.0, 1.0, 0.5, NAN, 2.0, 3.0});
  EXPECT_FALSE(c.usable());
  EXPECT_EQ(c.repeated, 1u);
  EXPECT_EQ(c.decreasing, 1u);
  EXPECT_EQ(c.non_finite, 1u);
  EXPECT_EQ(c.distinct, 4u);
  EXPECT_EQ(c.first_bad, 1u);
  EXPECT_EQ(c.describe(), "timestamps: 1 of 6 scans repeat the previous scan's time, 1 go back, 1 are not finite, "
                          "4 distinct, the first at scan 1");
  EXPECT_TRUE(checkTimestamps({0.0, 0.1, 0.2}).usable());
  EXPECT_TRUE(checkTimestamps({}).usable());
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
