#include <cmath>

#include <gtest/gtest.h>

#include <polarscan/simulation/portable_random.h>
#include <polarscan/simulation/ray_caster.h>

using namespace polarscan;
using namespace polarscan::simulation;

TEST(Pose2, ComposeInvertsRelativePose) {
  const Pose2 a{1.0, -2.0, 2.9}, b{-0.5, 0.7, -3.0};
  const Pose2 r = relativePose(a, b);
  const Pose2 back = composePose(a, r);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
  EXPECT_LE(std::abs(r.theta), M_PI);  // wrapped: 2.9 -> -3.0 is a small turn
  EXPECT_NEAR(r.theta, 2.0 * M_PI - 5.9, 1e-12);
}

TEST(PortableRandom, RangesAndMoments) {
  std::mt19937 rng = seededEngine(5, 0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const int k = uniformInt(rng, -2, 3);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 3);
    const double z = standardNormal(rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  // Standard errors over n = 20000 draws: 1 / sqrt(n) = 0.0071 for the mean, sqrt(2 / n) = 0.01 for the
  // second moment; 0.05 is 7 and 5 of them, so only a wrong distribution fails.
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(PortableRandom, StreamsAreReproducibleAndDistinct) {
  std::mt19937 a = seededEngine(1, 7), b = seededEngine(1, 7), c = seededEngine(1, 8), d = seededEngine(2, 7);
  const auto first = a();
  EXPECT_EQ(first, b());
  EXPECT_NE(first, c());
  EXPECT_NE(first, d());
}

TEST(CastScan, NoiseIsReproducibleAndRangesAreValid) {
  Scene room;
  room.walls = {{{-3, -3}, {3, -3}}, {{3, -3}, {3, 3}}, {{3, 3}, {-3, 3}}, {{-3, 3}, {-3, -3}}};
  room.discs = {{{1.0, 0.5}, 0.2}};
  const RangeSensor sensor = RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx, 0.02);
  std::mt19937 rng1 = seededEngine(3, 0), rng2 = seededEngine(3, 0);
  const PolarScan a = castScan(room, {0.1, 0.2, 0.3}, sensor, &rng1);
  const PolarScan b = castScan(room, {0.1, 0.2, 0.3}, sensor, &rng2);
  ASSERT_EQ(a.ranges.size(), 1081u);
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    ASSERT_EQ(a.ranges[i], b.ranges[i]) << "beam " << i;
    ASSERT_TRUE(std::isfinite(a.ranges[i]));  // closed room
    EXPECT_GE(a.ranges[i], sensor.range_min);
  }
  EXPECT_THROW(castScan(room, {}, sensor, nullptr), std::invalid_argument);
}
