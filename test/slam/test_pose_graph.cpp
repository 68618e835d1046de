// The pose graph alone: a square loop of noisy odometry closed by one true closure, and wrong closures that
// the robust loss must keep from bending it.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <polarscan/slam/pose_graph.h>

namespace polarscan {
namespace slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

/** \brief A square of 4 x 10 nodes 0.5 m apart, odometry with a 1 deg/side heading bias, and the truth. */
struct Square {
  std::vector<Pose2> truth;
  std::vector<PoseConstraint> odometry;
};

Square square() {
  Square s;
  Pose2 p = Pose2::Zero();
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 10; ++i) {
      s.truth.push_back(p);
      const Pose2 step(0.5, 0.0, i == 9 ? M_PI / 2 : 0.0);
      p = compose(p, step);
    }
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.01 * 0.01, 0.01 * 0.01, 0.5 * kDeg * 0.5 * kDeg).asDiagonal();
  for (std::size_t i = 0; i + 1 < s.truth.size(); ++i) {
    Pose2 z = between(s.truth[i], s.truth[i + 1]);
    z.z() += 0.1 * kDeg;  // heading bias: the loop does not close
    s.odometry.push_back({i, i + 1, z, cov, true});
  }
  return s;
}

PoseGraph build(const Square& s) {
  PoseGraph g;
  Pose2 p = s.truth.front();
  g.addNode(p);
  for (const auto& c : s.odometry) g.addNode(p = compose(p, c.relative));
  for (const auto& c : s.odometry) g.addConstraint(c, false);
  return g;
}

double maxError(const PoseGraph& g, const Square& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.truth.size(); ++i) e = std::max(e, (g.poses()[i].head<2>() - s.truth[i].head<2>()).norm());
  return e;
}

PoseConstraint trueClosure(const Square& s, std::size_t from, std::size_t to) {
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.01 * 0.01, 0.01 * 0.01, 0.25 * kDeg * 0.25 * kDeg).asDiagonal();
  return {from, to, between(s.truth[from], s.truth[to]), cov, true};
}

TEST(PoseGraph, TrueClosureRemovesTheDrift) {
  const Square s = square();
  PoseGraph g = build(s);
  const double drift = maxError(g, s);
  ASSERT_GT(drift, 0.2);  // the odometry alone ends far off
  g.addConstraint(trueClosure(s, 0, s.truth.size() - 1), true);
  const PoseGraphSummary summary = g.optimize();
  EXPECT_TRUE(summary.usable);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  EXPECT_LT(maxError(g, s), 0.05);
  EXPECT_EQ(g.poses().front(), s.truth.front());  // the first node is fixed
}

TEST(PoseGraph, WrongClosuresCannotBendTheMapUnderTheRobustLoss) {
  const Square s = square();
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::size_t> node(0, s.truth.size() - 1);
  std::vector<PoseConstraint> wrong;
  while (wrong.size() < 5) {
    const std::size_t a = node(rng), b = node(rng);
    if (a == b) continue;
    PoseConstraint c = trueClosure(s, std::min(a, b), std::max(a, b));
    c.relative += Pose2(1.5, -1.0, 30.0 * kDeg);  // a confident closure to the wrong place
    wrong.push_back(c);
  }
  // Three true closures as a real run has them, five wrong ones with the same confidence.
  const auto solve = [&](double loss_scale) {
    PoseGraphConfig config;
    config.closure_loss_scale = loss_scale;
    PoseGraph g(config);
    Pose2 p = s.truth.front();
    g.addNode(p);
    for (const auto& c : s.odometry) g.addNode(p = compose(p, c.relative));
    for (const auto& c : s.odometry) g.addConstraint(c, false);
    for (std::size_t to : {39u, 20u, 30u}) g.addConstraint(trueClosure(s, to == 39u ? 0u : to - 10u, to), true);
    for (const auto& c : wrong) g.addConstraint(c, true);
    g.optimize();
    return maxError(g, s);
  };
  const double robust = solve(1.0);
  EXPECT_LT(robust, 0.10) << "the Cauchy loss keeps the map within 10 cm of the truth";
  // The same closures with a (nearly) quadratic loss bend the map: the test could fail.
  EXPECT_GT(solve(1.0e6), 0.3);
}

TEST(PoseGraph, RejectsBadConstraints) {
  PoseGraph g;
  g.addNode(Pose2::Zero());
  g.addNode(Pose2(1, 0, 0));
  EXPECT_THROW(g.addConstraint({0, 2, Pose2::Zero(), Eigen::Matrix3d::Identity(), true}, false), std::invalid_argument);
  EXPECT_THROW(g.addConstraint({0, 1, Pose2::Zero(), Eigen::Matrix3d::Zero(), true}, false), std::invalid_argument);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 0) = NAN;
  EXPECT_THROW(g.addConstraint({0, 1, Pose2::Zero(), nan, true}, false), std::invalid_argument);
  PoseGraphConfig bad;
  bad.closure_loss_scale = 0.0;
  EXPECT_THROW(PoseGraph{bad}, std::invalid_argument);
}

TEST(PoseMath, ComposeBetweenAndCovariance) {
  const Pose2 a(1.0, 2.0, 0.5), b(-0.3, 0.7, 2.9);
  const Pose2 ab = compose(a, b);
  EXPECT_NEAR(ab.z(), wrapAngle(0.5 + 2.9), 1e-12);
  EXPECT_TRUE(between(a, ab).isApprox(b, 1e-12));
  // Covariance of a pure rotation uncertainty of a, seen at b's position: sigma^2 * |R b_xy|^2 across.
  Eigen::Matrix3d ca = Eigen::Matrix3d::Zero();
  ca(2, 2) = 0.01;
  const Eigen::Matrix3d c = composeCovariance(a, ca, b, Eigen::Matrix3d::Zero());
  EXPECT_NEAR(c(0, 0) + c(1, 1), 0.01 * b.head<2>().squaredNorm(), 1e-12);
  EXPECT_NEAR(c(2, 2), 0.01, 1e-15);
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
