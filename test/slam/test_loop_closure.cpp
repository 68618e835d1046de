// The loop closure detector's candidates: the uncertainty of a revisit comes along the odometry, or through
// a confirmed closure where that path is shorter; and where PSM cannot verify a pose the branch and bound
// found, the local map can.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <polarscan/slam/loop_closure.h>
#include <polarscan/slam/scan_deskew.h>

#include "slam_scenes.h"

namespace polarscan {
namespace slam {
namespace {

// A corridor driven out 20 m and back in 1 m steps: keyframe 40 is back at keyframe 0. Each odometry step is
// uncertain by 5 cm and 0.5 deg, so the 40 steps between them leave 0.7 m of uncertainty.
struct OutAndBack {
  std::vector<Keyframe> keyframes;
  std::vector<PoseConstraint> odometry;
  OutAndBack() {
    const double st = 0.05, sr = 0.5 * M_PI / 180.0;
    const Eigen::Matrix3d step = Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
    for (int i = 0; i <= 40; ++i) {
      Keyframe k;
      k.scan_index = static_cast<std::size_t>(i);
      k.pose = i <= 20 ? Pose2(i, 0.0, 0.0) : Pose2(40 - i, 0.2, M_PI);
      keyframes.push_back(k);
    }
    for (std::size_t i = 0; i + 1 < keyframes.size(); ++i)
      odometry.push_back({i, i + 1, between(keyframes[i].pose, keyframes[i + 1].pose), step, true});
  }
  PoseConstraint closure(std::size_t from, std::size_t to) const {
    const Eigen::Matrix3d c = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
    return {from, to, between(keyframes[from].pose, keyframes[to].pose), c, true};
  }
};

double translationSigma(const Eigen::Matrix3d& c) {
  const Eigen::Matrix2d t = c.topLeftCorner<2, 2>();
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(t).eigenvalues().maxCoeff());
}

// The candidate `j` of the last keyframe (index 0 where it is none).
LoopClosureDetector::Candidate candidate(const LoopClosureDetector& detector, const OutAndBack& run, std::size_t j) {
  for (const auto& c : detector.candidates(run.keyframes, run.odometry))
    if (c.index == j) return c;
  return {};
}

TEST(LoopClosureCandidates, AConfirmedClosureNearbyShortensTheUncertaintyOfARevisit) {
  const OutAndBack run;
  LoopClosureConfig config;
  // Along the odometry, keyframe 0 is about 0.7 m uncertain from keyframe 40: branch and bound would search it.
  LoopClosureDetector plain(config);
  const auto alone = candidate(plain, run, 0);
  EXPECT_FALSE(alone.shortcut);
  EXPECT_GT(translationSigma(alone.covariance), 2.0 * config.guess_search_sigma);

  // A confirmed closure 2 <-> 38 leaves 2 + 2 odometry steps between 0 and 40: about 10 cm.
  LoopClosureDetector closed(config);
  closed.confirm(run.closure(2, 38));
  const auto through = candidate(closed, run, 0);
  EXPECT_TRUE(through.shortcut);
  EXPECT_LT(translationSigma(through.through), config.guess_search_sigma);
  EXPECT_GT(translationSigma(through.through), 0.05);  // 4 steps of 5 cm, at least 2 of them in series

  // One confirmed far from both (10 <-> 30) is no shorter path within the guess's bound.
  LoopClosureDetector far(config);
  far.confirm(run.closure(10, 30));
  const auto elsewhere = candidate(far, run, 0);
  EXPECT_FALSE(elsewhere.shortcut);
  EXPECT_GT(translationSigma(elsewhere.covariance), 2.0 * config.guess_search_sigma);
}

// Out along the loop room's lower corridor and back, keyframes 1 m apart, turning on the spot at the end to look
// along the way out again; the estimates of the way back are 0.4 m and 3 deg off (drift), so this revisit of
// keyframe 1 is searched by branch and bound. The last scan returns on every sixth beam only (31 of 181; a
// crowd): too few bearings for PSM, which needs 40 in common.
struct SparseRevisit {
  std::vector<Keyframe> keyframes;
  std::vector<PoseConstraint> odometry;
  std::vector<Pose2> truth;
  SparseRevisit() {
    const simulation::Scene scene = test::loopRoom();
    const auto sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
    std::mt19937 rng(11);
    const Pose2 drift(0.4, 0.0, 3.0 * M_PI / 180.0);
    for (int i = 0; i <= 23; ++i) {
      const bool back = i > 11;
      const Pose2 p = i == 23 ? Pose2(-5.0, -3.1, 0.05) : back ? Pose2(5.0 - (i - 12), -3.0, M_PI) : Pose2(-6.0 + i, -3.25, 0.0);
      Keyframe k;
      k.scan_index = static_cast<std::size_t>(i);
      k.scan = simulation::castScan(scene, {p.x(), p.y(), p.z()}, sensor, &rng);
      if (i == 23)
        for (std::size_t b = 0; b < k.scan.ranges.size(); ++b)
          if (b % 6 != 0) k.scan.ranges[b] = std::numeric_limits<float>::quiet_NaN();
      k.points = deskewedPoints(k.scan, Pose2::Zero(), ScanTiming(), LoopClosureConfig().refinement.max_range);
      k.pose = back ? compose(drift, p) : p;
      keyframes.push_back(k);
      truth.push_back(p);
    }
    for (std::size_t i = 0; i + 1 < keyframes.size(); ++i)
      odometry.push_back({i, i + 1, between(keyframes[i].pose, keyframes[i + 1].pose),
                          diagonalCovariance(0.05, 0.5 * M_PI / 180.0), true});
  }
};

TEST(LoopClosureVerification, WherePsmFailsTheLocalMapVerifiesTheSearchsPose) {
  const SparseRevisit run;
  const std::size_t last = run.keyframes.size() - 1;
  const auto closuresOfTheLast = [&](bool verify_by_map, LoopClosureStats* stats) {
    LoopClosureConfig config;
    config.verify_by_map = verify_by_map;
    LoopClosureDetector detector(config);
    const std::vector<LoopClosure> found = detector.detect(run.keyframes, run.odometry);
    *stats = detector.stats();
    return found;
  };
  LoopClosureStats by_psm, by_map;
  EXPECT_TRUE(closuresOfTheLast(false, &by_psm).empty()) << "PSM alone cannot verify the sparse scan";
  EXPECT_GE(by_psm.searches, 1u) << "the drift sends the revisit to branch and bound";
  EXPECT_GE(by_psm.not_converged, 1u);
  const std::vector<LoopClosure> found = closuresOfTheLast(true, &by_map);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(by_map.by_map, found.size());
  for (const LoopClosure& c : found) {
    EXPECT_EQ(c.constraint.to, last);
    const Pose2 truth = between(run.truth[c.constraint.from], run.truth[last]);
    EXPECT_LT((c.constraint.relative.head<2>() - truth.head<2>()).norm(), 0.05) << "from keyframe " << c.constraint.from;
    EXPECT_LT(std::abs(wrapAngle(c.constraint.relative.z() - truth.z())), 1.0 * M_PI / 180.0);
  }
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
