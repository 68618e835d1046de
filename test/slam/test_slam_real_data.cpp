// SLAM on real logs: the bundled MIT CSAIL extract (always), and from ../shared/data the whole MIT CSAIL log
// on all 1172 relations and the leg_tracker stationary bag (skipped where absent, see test/shared_data.h).
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include <polarscan/io/relations.h>
#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/map_consistency.h>
#include <polarscan/slam/scan_deskew.h>
#include <polarscan/slam/slam.h>
#include <polarscan/slam/trajectory_metrics.h>

#include "../shared_data.h"

namespace polarscan {
namespace slam {
namespace {

const std::string kData = POLARSCAN_DATA_DIR;
// ../shared/data, or $POLARSCAN_SHARED_DATA as scripts/results.sh reads it.
const std::string kShared = std::getenv("POLARSCAN_SHARED_DATA") ? std::getenv("POLARSCAN_SHARED_DATA")
                                                                 : POLARSCAN_SHARED_DATA_DIR;
constexpr double kDeg = M_PI / 180.0;

// The SICK LMS200 of MIT CSAIL at 0.5 deg: a 6.67 ms sweep, the odd beams one mirror turn (13.33 ms) later.
ScanTiming lms200Interlaced() { return ScanTiming{6.67e-3, 13.33e-3}; }

Trajectory runOn(const ScanLog& log, bool closures, bool robust = false, const ScanTiming& timing = ScanTiming()) {
  SlamConfig config;
  config.loop_closures = closures;
  config.odometry.timing = timing;
  config.odometry.matcher.robust = robust;
  config.loop_closure.matcher.robust = robust;
  Slam slam(config);
  slam.setOrigin(log.origin);
  for (const auto& s : log.scans) slam.add(s.frame);
  slam.finish();
  Trajectory t;
  for (const auto& s : log.scans) t.times.push_back(s.frame.timestamp);
  t.poses = slam.trajectory();
  return t;
}

Trajectory logOdometry(const ScanLog& log) {
  Trajectory t;
  for (const auto& s : log.scans) {
    t.times.push_back(s.frame.timestamp);
    t.poses.push_back(*s.frame.odometry);
  }
  return t;
}

TEST(SlamRealData, BundledMitExtractBeatsTheLogOdometry) {
  const ScanLog log = readCarmenScans(kData + "/mit-csail/mit-csail_extract.clf");
  const auto relations = io::readRelations(kData + "/mit-csail/mit-csail_extract.relations");
  const RelationEvaluation odometry = evaluateRelations(logOdometry(log), relations);
  const RelationEvaluation psm = evaluateRelations(runOn(log, false), relations);
  const RelationEvaluation slam = evaluateRelations(runOn(log, true), relations);
  ASSERT_EQ(slam.errors.size(), relations.size());
  // Measured: odometry 5.2 cm / 0.66 deg, PSM odometry 3.5 cm / 0.20 deg, SLAM 3.5 cm / 0.19 deg.
  EXPECT_LT(psm.statistics.mean_translation, 0.8 * odometry.statistics.mean_translation);
  EXPECT_LT(psm.statistics.mean_rotation, 0.5 * odometry.statistics.mean_rotation);
  EXPECT_LT(slam.statistics.mean_translation, 0.045);
  EXPECT_LT(slam.statistics.mean_rotation, 0.3 * kDeg);
}

TEST(SlamRealData, WholeMitCsailLogOnAllRelations) {
  const std::string clf = kShared + "/mit-csail/mit-csail_FLASER.clf";
  POLARSCAN_REQUIRE_SHARED_FILE(clf);
  const ScanLog log = readCarmenScans(clf);
  const auto relations = io::readRelations(kShared + "/mit-csail/mit-csail.relations");
  ASSERT_EQ(relations.size(), 1172u);
  const RelationEvaluation psm = evaluateRelations(runOn(log, false, false, lms200Interlaced()), relations);
  const Trajectory trajectory = runOn(log, true, false, lms200Interlaced());
  const RelationEvaluation slam = evaluateRelations(trajectory, relations);
  ASSERT_EQ(slam.errors.size(), 1172u);
  // Measured (docs/slam.md): PSM odometry 9.2 cm / 0.41 deg (its drift on the 128 long relations; 23 cm / 0.84 deg
  // before scans PSM could not match were placed on the map), SLAM 2.6 cm / 0.31 deg. The loops must close: SLAM
  // under half the odometry's error.
  EXPECT_LT(slam.statistics.mean_translation, 0.5 * psm.statistics.mean_translation);
  EXPECT_LT(slam.statistics.mean_translation, 0.03);
  EXPECT_LT(slam.statistics.mean_rotation, 0.35 * kDeg);
  EXPECT_LT(slam.statistics.max_translation, 0.5);

  // The scans of the local relations' chain lie tighter on each other by SLAM's poses than by the poses the
  // relations chain to (measured 8.1 mm against 13.4 mm): the 2.5 cm left on the local relations is not a
  // misalignment the scans show.
  const Trajectory chain = chainRelations(relations);
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<Pose2> estimated, chained;
  for (std::size_t c = 0; c < chain.times.size(); ++c) {
    const long i = io::findNearestTimestamp(trajectory.times, chain.times[c]);
    ASSERT_GE(i, 1);
    const Pose2 velocity = between(trajectory.poses[i - 1], trajectory.poses[i + 1]) /
                           (trajectory.times[i + 1] - trajectory.times[i - 1]);
    points.push_back(deskewedPoints(log.scans[i].frame.scan, velocity, lms200Interlaced(), 20.0));
    estimated.push_back(trajectory.poses[i]);
    chained.push_back(chain.poses[c]);
  }
  const MapConsistency by_slam = mapConsistency(points, estimated), by_relations = mapConsistency(points, chained);
  EXPECT_LT(by_slam.mean_distance, 0.75 * by_relations.mean_distance);
  // Refined against their neighbours' map, the relations' poses move about as far as their disagreement with
  // SLAM (measured 17.7 mm), SLAM's several times less (3.1 mm; true poses of simulated scans: 3.2 mm).
  EXPECT_GT(by_relations.mean_shift_translation, 0.01);
  EXPECT_LT(by_slam.mean_shift_translation, 0.33 * by_relations.mean_shift_translation);
  EXPECT_GT(by_slam.matched, by_relations.matched);
}

TEST(SlamRealData, StationaryBagDoesNotDrift) {
  const std::string bag = kShared + "/leg_tracker_people/demo_stationary_simple_environment.bag";
  POLARSCAN_REQUIRE_SHARED_FILE(bag);
  const ScanLog log = readBagScans(bag, "/scan");
  ASSERT_EQ(log.scans.size(), 1265u);
  for (bool robust : {false, true}) {
    const Trajectory t = runOn(log, false, robust);
    // Drift: where the odometry ends and where it is on average. Single scans jitter by the match noise
    // with people walking through (measured: at most 1.9 cm, 0.56 deg).
    double mean = 0.0, worst = 0.0;
    for (const Pose2& p : t.poses) {
      mean += p.head<2>().norm() / static_cast<double>(t.poses.size());
      worst = std::max(worst, p.head<2>().norm());
      EXPECT_LT(std::abs(p.z()), 1.0 * kDeg);
    }
    EXPECT_LT(t.poses.back().head<2>().norm(), 0.01) << (robust ? "psm+moved" : "psm");
    EXPECT_LT(mean, 0.01);
    EXPECT_LT(worst, 0.03);
  }
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
