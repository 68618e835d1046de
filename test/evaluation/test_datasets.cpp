#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/evaluation/datasets.h>
#include <polarscan/evaluation/evaluate.h>
#include <polarscan/io/scan_pcd.h>
#include <polarscan/simulation/truth_table.h>

#include "../shared_data.h"

namespace polarscan {
namespace evaluation {
namespace {

io::LaserScan fiveBeamScan(double timestamp, float range) {
  io::LaserScan scan;
  scan.angle_min = -0.2;
  scan.angle_increment = 0.1;
  scan.ranges.assign(5, range);
  scan.timestamp = timestamp;
  return scan;
}

io::CarmenRecord flaser(double t, const io::Pose2D& laser, const io::Pose2D& odom) {
  io::CarmenRecord r;
  r.type = io::CarmenMessage::kFlaser;
  r.timestamp = t;
  r.laser = laser;
  r.odom = odom;
  r.scan = fiveBeamScan(t, 2.0f);
  return r;
}

Eigen::Vector3d relative(const io::Pose2D& a, const io::Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.theta - a.theta, 2.0 * M_PI)};
}

io::Keyframe keyframe(double t, const io::Pose2D& corrected, const io::Pose2D& odometry,
                      const io::Pose2D& delta) {
  io::Keyframe k;
  k.scan = flaser(t, corrected, corrected);
  k.corrected = corrected;
  k.odometry = odometry;
  k.has_odometry = true;
  k.odometry_delta = delta;
  return k;
}

TEST(KeyframePairs, TruthFromCorrectedPosesGuessFromOdometryDelta) {
  const io::Pose2D c0{0, 0, 0}, c1{1.0, 0.2, 0.3}, c2{2.0, 0.1, 0.5};
  const io::Pose2D delta1{0.95, 0.25, 0.28};
  std::vector<io::Keyframe> keyframes{
      keyframe(1.0, c0, c0, {}),
      keyframe(2.0, c1, {0.9, 0.3, 0.28}, delta1),
      keyframe(3.0, c2, c1, {}),  // the last ODOM before it is the echo of c1: no odometry in between
  };
  LoadStats stats;
  const auto pairs = keyframePairs(keyframes, 0, &stats);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(stats.candidates, 2u);
  EXPECT_EQ(stats.kept, 2u);
  EXPECT_EQ(stats.without_odometry, 1u);
  EXPECT_TRUE(pairs[0].truth.isApprox(relative(c0, c1), 1e-12));
  EXPECT_TRUE(pairs[0].guess.isApprox(Eigen::Vector3d(0.95, 0.25, 0.28), 1e-12));
  EXPECT_TRUE(pairs[1].truth.isApprox(relative(c1, c2), 1e-12));
  EXPECT_TRUE(pairs[1].guess.isZero());
  // Consecutive pairs share the keyframe scan between them.
  EXPECT_EQ(pairs[0].current, pairs[1].reference);
  EXPECT_EQ(pairs[0].reference->size(), 5u);
  EXPECT_EQ(pairs[0].id, "1");
  EXPECT_EQ(keyframePairs(keyframes, 1).size(), 1u);
}

TEST(RelationPairs, MatchesTimestampsAndFiltersByGap) {
  const io::Pose2D p0{0, 0, 0}, p1{0.3, 0.1, 0.1}, p2{4, 0, 1};
  std::vector<io::CarmenRecord> scans{flaser(100.0, p0, p0), flaser(100.2, p1, p1), flaser(105.0, p2, p2)};
  std::vector<io::Relation> relations(4);
  relations[0].t1 = 100.0; relations[0].t2 = 100.2; relations[0].x = 0.31; relations[0].yaw = 0.09;
  relations[1].t1 = 100.0; relations[1].t2 = 105.0;   // 5 s apart
  relations[2].t1 = 100.0; relations[2].t2 = 100.5;   // no scan at 100.5
  relations[3].t1 = 100.2005; relations[3].t2 = 100.0;  // within 1 ms, reversed order is allowed
  LoadStats stats;
  const auto pairs = relationPairs(scans, relations, 2.0, 0, &stats);
  EXPECT_EQ(stats.candidates, 4u);
  EXPECT_EQ(stats.too_far_apart, 1u);
  EXPECT_EQ(stats.scan_not_found, 1u);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_TRUE(pairs[0].truth.isApprox(Eigen::Vector3d(0.31, 0, 0.09), 1e-12));
  EXPECT_TRUE(pairs[0].guess.isApprox(relative(p0, p1), 1e-12));
  EXPECT_TRUE(pairs[1].guess.isApprox(relative(p1, p0), 1e-12));
  EXPECT_EQ(pairs[0].id, "100.000000-100.200000");
  EXPECT_EQ(relationPairs(scans, relations, 10.0).size(), 3u);
  EXPECT_THROW(relationPairs(scans, relations, 0.0), std::invalid_argument);
}

TEST(LoadPairDirectory, ReadsTheSimulatorFormat) {
  const auto dir = std::filesystem::temp_directory_path() / ("polarscan_eval_pairs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  PolarScan scan;
  scan.geometry = ScanGeometry::centered(5, 0.4);
  scan.ranges = {1.0f, 1.1f, std::nanf(""), 1.3f, 1.4f};
  ScanCloud cloud;
  fromPolarScan(scan, cloud);
  io::saveScanPCD((dir / "a_ref.pcd").string(), cloud, scan.geometry);
  io::saveScanPCD((dir / "a_cur.pcd").string(), cloud, scan.geometry);
  simulation::TruthRow row;
  row.id = "a";
  row.family = "office";
  row.dx = 0.1;
  row.dy = -0.2;
  row.dtheta = 0.05;
  row.movers = 2;
  {
    std::ofstream out(dir / "truth.tsv");
    simulation::writeTruthTable(out, {row});
  }
  const auto pairs = loadPairDirectory(dir.string());
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].id, "a");
  EXPECT_EQ(pairs[0].family, "office");
  EXPECT_TRUE(pairs[0].truth.isApprox(Eigen::Vector3d(0.1, -0.2, 0.05), 1e-9));
  EXPECT_TRUE(pairs[0].guess.isZero());
  EXPECT_EQ(pairs[0].current->size(), 5u);
  EXPECT_FALSE(std::isfinite(pairs[0].current->points[2].x));

  std::filesystem::remove(dir / "a_cur.pcd");
  try {
    loadPairDirectory(dir.string());
    FAIL() << "expected an error for the missing PCD";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("a_cur.pcd"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(loadPairDirectory(dir.string()), std::exception);
}

const std::string kData = POLARSCAN_DATA_DIR;

TEST(LoadRelationPairs, MitCsailExtract) {
  const std::string log = kData + "/mit-csail/mit-csail_extract.clf";
  const std::string rel = kData + "/mit-csail/mit-csail_extract.relations";
  // The repository's own data: missing is a failure, never a skip.
  ASSERT_TRUE(std::filesystem::exists(log) && std::filesystem::exists(rel)) << "no extract in " << kData;
  LoadStats stats;
  const auto pairs = loadRelationPairs(log, rel, 2.0, 0, &stats);
  EXPECT_EQ(stats.candidates, io::readRelations(rel).size());
  EXPECT_EQ(stats.kept + stats.too_far_apart + stats.scan_not_found, stats.candidates);
  ASSERT_FALSE(pairs.empty());
  // Odometry over a fraction of a second stays near the relation, and the scans have the log's 361 beams.
  std::vector<double> guess_errors;
  for (const auto& p : pairs) {
    EXPECT_EQ(p.reference->size(), 361u);
    guess_errors.push_back(poseError(p.guess, p.truth).translation);
  }
  EXPECT_LT(median(guess_errors), 0.1);
}

TEST(LoadRelationPairs, OnTheBundledMitCsailExtractPsmAndThePipelineBeatOdometry) {
  // A floor on real data in the repository: matching must improve on the odometry guess it starts from,
  // in translation and in rotation (Kuemmerle's metric: a failed match scores its guess).
  const auto pairs = loadRelationPairs(kData + "/mit-csail/mit-csail_extract.clf",
                                       kData + "/mit-csail/mit-csail_extract.relations");
  ASSERT_EQ(pairs.size(), 31u);
  EvaluationOptions options;
  options.include_guess_row = true;
  const auto results = evaluateMethods(pairs, {parseMethod("psm"), parseMethod("psm+moved")}, options);
  const auto summaries = summarizeByMethod(results, false);
  ASSERT_EQ(summaries.size(), 3u);
  const Summary& odometry = summaries[0];
  ASSERT_EQ(odometry.method, "odometry");
  for (std::size_t k = 1; k < summaries.size(); ++k) {
    EXPECT_EQ(summaries[k].converged, summaries[k].pairs) << summaries[k].method;
    EXPECT_LT(summaries[k].mean_translation, odometry.mean_translation) << summaries[k].method;
    EXPECT_LT(summaries[k].mean_rotation, odometry.mean_rotation) << summaries[k].method;
    // The stated bound: on average a match lies inside the evaluation's success radius, 5 cm / 1 deg.
    EXPECT_LT(summaries[k].mean_translation, 0.05) << summaries[k].method;
    EXPECT_LT(summaries[k].mean_rotation, 1.0 * M_PI / 180.0) << summaries[k].method;
  }
}

TEST(LoadKeyframePairs, CsailCorrectedExtract) {
  const std::string log = kData + "/radish-corrected/csail-corrected_extract.log.gz";
  ASSERT_TRUE(std::filesystem::exists(log)) << "no extract " << log;
  std::size_t keyframes = 0;
  io::CarmenLogReader reader(log);
  io::CarmenRecord r;
  while (reader.next(r)) keyframes += r.hasScan() ? 1 : 0;
  LoadStats stats;
  const auto pairs = loadKeyframePairs(log, 0, &stats);
  ASSERT_EQ(pairs.size(), keyframes - 1);
  EXPECT_LT(stats.without_odometry, pairs.size());
  // The odometry differs from the corrected motion (it would be identical if the correction leaked into the
  // guess) but stays within a robot's drift between keyframes (about 1 m / 0.5 rad apart).
  std::size_t differing = 0;
  for (const auto& p : pairs) {
    const PoseError e = poseError(p.guess, p.truth);
    if (e.translation > 1e-4 || e.rotation > 1e-4) ++differing;
    EXPECT_LT(e.translation, 0.5) << p.id;
  }
  EXPECT_GT(differing, pairs.size() / 2);
  EXPECT_EQ(loadKeyframePairs(log, 2).size(), 2u);
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan

namespace polarscan {
namespace evaluation {
namespace {

TEST(LoadStationaryBagPairs, EveryScanAgainstTheFirst) {
  const std::string bag = std::string(POLARSCAN_SHARED_DATA_DIR) +
                          "/leg_tracker_people/demo_stationary_simple_environment.bag";
  POLARSCAN_REQUIRE_SHARED_FILE(bag);
  LoadStats stats;
  const auto pairs = loadStationaryBagPairs(bag, "/scan", 5, &stats);
  ASSERT_EQ(pairs.size(), 5u);
  EXPECT_EQ(stats.kept, 5u);
  for (const auto& p : pairs) {
    EXPECT_EQ(p.reference, pairs.front().reference);
    EXPECT_NE(p.current, p.reference);
    EXPECT_TRUE(p.truth.isZero());
    EXPECT_TRUE(p.guess.isZero());
    EXPECT_EQ(p.current->size(), 512u);  // the bag's 512-beam scans, one point per beam
  }
  EXPECT_EQ(pairs.front().id, "1");
  EXPECT_THROW(loadStationaryBagPairs(bag, "/no_such_topic", 5), std::exception);
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
