#include <cmath>

#include <gtest/gtest.h>

#include <polarscan/evaluation/metrics.h>

namespace polarscan {
namespace evaluation {
namespace {

constexpr double kDeg = M_PI / 180.0;

PairResult result(const std::string& id, const std::string& family, const Eigen::Vector3d& truth,
                  const Eigen::Vector3d& pose, bool converged, const Eigen::Vector3d& guess = Eigen::Vector3d::Zero()) {
  PairResult r;
  r.id = id;
  r.family = family;
  r.method = "m";
  r.truth = truth;
  r.guess = guess;
  r.outcome.pose = pose;
  r.outcome.converged = converged;
  return r;
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25 + 6.0 * M_PI), 0.25, 1e-9);
}

TEST(PoseError, KnownOffsetGivesKnownError) {
  const PoseError e = poseError({1.03, 2.04, 0.1 + 2.0 * kDeg}, {1.0, 2.0, 0.1});
  EXPECT_NEAR(e.translation, 0.05, 1e-12);
  EXPECT_NEAR(e.rotation, 2.0 * kDeg, 1e-12);
}

TEST(PoseError, RotationErrorWrapsAcrossPi) {
  const PoseError e = poseError({0, 0, M_PI - 0.01}, {0, 0, -M_PI + 0.01});
  EXPECT_NEAR(e.rotation, 0.02, 1e-12);
}

TEST(Summary, PerfectMatcherScoresFullMarks) {
  std::vector<PairResult> rs;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d truth(0.1 * i, -0.02 * i, 0.01 * i);
    rs.push_back(result(std::to_string(i), "office", truth, truth, true));
  }
  const Summary s = summarize(rs);
  EXPECT_EQ(s.pairs, 10u);
  EXPECT_EQ(s.converged, 10u);
  ASSERT_EQ(s.success_rate.size(), 2u);
  EXPECT_DOUBLE_EQ(s.success_rate[0], 1.0);
  EXPECT_DOUBLE_EQ(s.success_rate[1], 1.0);
  EXPECT_NEAR(s.mean_translation, 0.0, 1e-12);
  EXPECT_NEAR(s.median_rotation, 0.0, 1e-12);
  EXPECT_EQ(s.family, "office");
}

TEST(Summary, ThresholdsSplitByTranslationAndRotation) {
  const Eigen::Vector3d truth(0.2, 0.1, 0.05);
  std::vector<PairResult> rs{
      result("a", "", truth, truth + Eigen::Vector3d(0.04, 0, 0), true),           // both
      result("b", "", truth, truth + Eigen::Vector3d(0.07, 0, 0), true),           // 10 cm only
      result("c", "", truth, truth + Eigen::Vector3d(0, 0, 1.5 * kDeg), true),     // 2 deg only
      result("d", "", truth, truth + Eigen::Vector3d(0.2, 0, 0), true),            // neither
  };
  const Summary s = summarize(rs);
  EXPECT_DOUBLE_EQ(s.success_rate[0], 0.25);
  EXPECT_DOUBLE_EQ(s.success_rate[1], 0.75);
  EXPECT_NEAR(s.mean_translation, (0.04 + 0.07 + 0.0 + 0.2) / 4.0, 1e-12);
  EXPECT_NEAR(s.median_translation, (0.04 + 0.07) / 2.0, 1e-12);
}

TEST(Summary, FailedMatchFallsBackToGuessAndCountsAsFailed) {
  const Eigen::Vector3d truth(0.3, 0, 0);
  const Eigen::Vector3d guess(0.25, 0, 0);  // 5 cm off
  // The matcher's pose equals the truth but it did not converge: it must not count, and its error is the guess's.
  std::vector<PairResult> rs{result("a", "", truth, truth, false, guess)};
  const Summary s = summarize(rs);
  EXPECT_EQ(s.converged, 0u);
  EXPECT_DOUBLE_EQ(s.success_rate[0], 0.0);
  EXPECT_DOUBLE_EQ(s.success_rate[1], 0.0);
  EXPECT_NEAR(s.mean_translation, 0.05, 1e-12);
  EXPECT_NEAR(rs[0].matchError().translation, 0.0, 1e-12);
}

TEST(Summary, GuessOnlyRowHasTheGuessError) {
  const PairResult r = guessOnlyResult("a", "", {0.1, 0.2, 0.0}, {0.1, 0.2, 3.0 * kDeg});
  EXPECT_TRUE(r.outcome.converged);
  EXPECT_NEAR(r.effectiveError().rotation, 3.0 * kDeg, 1e-12);
  EXPECT_EQ(r.method, "odometry");
}

TEST(Summary, StandardDeviationIsTheSampleOne) {
  std::vector<PairResult> rs{result("a", "", {0, 0, 0}, {0.01, 0, 0}, true),
                             result("b", "", {0, 0, 0}, {0.03, 0, 0}, true)};
  EXPECT_NEAR(summarize(rs).std_translation, std::sqrt(2.0) * 0.01, 1e-12);
}

TEST(SummarizeByMethod, OverallRowThenOnePerFamily) {
  std::vector<PairResult> rs;
  rs.push_back(result("1", "office", {0, 0, 0}, {0, 0, 0}, true));
  rs.push_back(result("2", "hall", {0, 0, 0}, {1, 0, 0}, true));
  rs.push_back(result("3", "office", {0, 0, 0}, {0, 0, 0}, true));
  PairResult other = result("1", "office", {0, 0, 0}, {0, 0, 0}, false);
  other.method = "n";
  rs.push_back(other);
  const auto summaries = summarizeByMethod(rs, true);
  ASSERT_EQ(summaries.size(), 5u);  // m, m/hall, m/office, n, n/office
  EXPECT_EQ(summaries[0].method, "m");
  EXPECT_EQ(summaries[0].family, "");
  EXPECT_EQ(summaries[0].pairs, 3u);
  EXPECT_NEAR(summaries[0].success_rate[0], 2.0 / 3.0, 1e-12);
  EXPECT_EQ(summaries[1].family, "hall");
  EXPECT_DOUBLE_EQ(summaries[1].success_rate[0], 0.0);
  EXPECT_EQ(summaries[2].family, "office");
  EXPECT_DOUBLE_EQ(summaries[2].success_rate[0], 1.0);
  EXPECT_EQ(summaries[3].method, "n");
  EXPECT_EQ(summaries[4].family, "office");
  EXPECT_EQ(summarizeByMethod(rs, false).size(), 2u);
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

}  // namespace
}  // namespace evaluation
}  // namespace polarscan
