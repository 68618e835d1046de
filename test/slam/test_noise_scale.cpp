// The online scale of a motion prior's noise model (issue 17): it recovers how far the prior's errors are
// from the model, net of the matches' own variance, and wrong matches under half of the samples do not move it.
#include <random>

#include <gtest/gtest.h>

#include <polarscan/slam/noise_scale.h>

namespace polarscan {
namespace slam {
namespace {

// Model: 2 cm and 1 deg. The prior's true errors are `scale` times those; the matches add their own noise.
struct Draws {
  double scale = 1.0;
  double match_sigma_t = 0.0, match_sigma_r = 0.0;
  double outlier_share = 0.0;
};

NoiseScale estimate(const Draws& d, std::size_t n, unsigned seed) {
  NoiseScaleConfig config;
  config.window = n;
  NoiseScale s(config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  const double st = 0.02, sr = 0.0175;
  const Eigen::Matrix3d model = Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
  const Eigen::Matrix3d match =
      Eigen::Vector3d(d.match_sigma_t * d.match_sigma_t, d.match_sigma_t * d.match_sigma_t,
                      d.match_sigma_r * d.match_sigma_r).asDiagonal();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d e(normal(rng) * st * d.scale + normal(rng) * d.match_sigma_t,
                      normal(rng) * st * d.scale + normal(rng) * d.match_sigma_t,
                      normal(rng) * sr * d.scale + normal(rng) * d.match_sigma_r);
    if (uniform(rng) < d.outlier_share) e = Eigen::Vector3d(1.0, -2.0, 0.5);  // a wrong match, far off
    s.add(e, model, match);
  }
  return s;
}

TEST(NoiseScale, RecoversTheScaleOfThePriorsErrors) {
  for (const double scale : {0.2, 1.0, 4.0}) {
    const NoiseScale s = estimate({scale}, 2000, 7);
    EXPECT_NEAR(s.translation(), scale, 0.1 * scale) << scale;
    EXPECT_NEAR(s.rotation(), scale, 0.1 * scale) << scale;
  }
}

TEST(NoiseScale, TakesTheMatchesOwnVarianceOut) {
  // The matches are twice as noisy as the prior: the errors' spread is sqrt(5) times the prior's.
  const NoiseScale s = estimate({0.5, 0.02, 0.0175}, 4000, 11);
  EXPECT_NEAR(s.translation(), 0.5, 0.1);
  EXPECT_NEAR(s.rotation(), 0.5, 0.1);
}

TEST(NoiseScale, AFifthOfWrongMatchesRaiseItByUnderAHalf) {
  // The median moves to the 62.5th percentile: 1.19 (chi^2, 2 dof) and 1.32 (1 dof) times the truth.
  const NoiseScale s = estimate({1.0, 0.0, 0.0, 0.2}, 2000, 3);
  EXPECT_GT(s.translation(), 0.95);
  EXPECT_LT(s.translation(), 1.5);
  EXPECT_GT(s.rotation(), 0.95);
  EXPECT_LT(s.rotation(), 1.5);
}

TEST(NoiseScale, StaysAtOneUntilEnoughSamplesAndWithinItsBounds) {
  NoiseScaleConfig config;
  NoiseScale s(config);
  const Eigen::Matrix3d model = Eigen::Matrix3d::Identity() * 1e-4;
  for (std::size_t i = 0; i + 1 < config.min_samples; ++i) s.add(Eigen::Vector3d(1.0, 1.0, 1.0), model, model * 0.0);
  EXPECT_EQ(s.translation(), 1.0);
  s.add(Eigen::Vector3d(1.0, 1.0, 1.0), model, model * 0.0);
  EXPECT_EQ(s.translation(), config.max_scale);  // errors of 100 sigma: clamped
  EXPECT_EQ(s.scaled(model)(0, 0), model(0, 0) * config.max_scale * config.max_scale);
}

TEST(NoiseScale, RejectsParametersOutOfRange) {
  NoiseScaleConfig c;
  c.min_samples = c.window + 1;
  EXPECT_THROW(NoiseScale{c}, std::invalid_argument);
  c = NoiseScaleConfig();
  c.min_scale = 0.0;
  EXPECT_THROW(NoiseScale{c}, std::invalid_argument);
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
