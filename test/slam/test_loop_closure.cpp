// The loop closure detector's candidates: the uncertainty of a revisit comes along the odometry, or through
// a confirmed closure where that path is shorter.
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <polarscan/slam/loop_closure.h>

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

}  // namespace
}  // namespace slam
}  // namespace polarscan
