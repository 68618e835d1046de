// Each stage of the scan restoration on hand-computable inputs (Lee, Lee & Lee 2013, Section 3, App. A).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <polarscan/filters/bearing_resampling.h>
#include <polarscan/filters/curvature_function.h>
#include <polarscan/filters/interpolation.h>
#include <polarscan/filters/restoration_targets.h>
#include <polarscan/filters/segmentation.h>
#include <polarscan/filters/target_size_bounds.h>

namespace polarscan {
namespace {

constexpr double kDeg = M_PI / 180.0;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

PolarScan scanOf(const std::vector<float>& ranges, double increment = 1.0 * kDeg) {
  PolarScan scan;
  scan.geometry.angle_min = 0.0;
  scan.geometry.angle_increment = increment;
  scan.geometry.beam_count = ranges.size();
  scan.ranges = ranges;
  return scan;
}

ScanSegmentation segmentOf(const std::vector<float>& ranges, const SegmentationParameters& p = {},
                           double increment = 1.0 * kDeg) {
  const PolarScan scan = scanOf(ranges, increment);
  ScanPoints points;
  toScanPoints(scan, points);
  ScanSegmentation s;
  segmentScan(scan, points, p, s);
  return s;
}

/** One segment over all given points. */
ScanSegmentation oneSegment(std::size_t n) {
  ScanSegmentation s;
  s.segments.push_back(Segment{0, n - 1});
  s.breakpoint.assign(n, 0);
  s.segment_index.assign(n, 0);
  return s;
}

// --- Appendix A -------------------------------------------------------------------------------------

TEST(TargetSizeBounds, ReproducesTableA1UpperBoundAndTheConsistentLowerBound) {
  const TargetSizeBounds b = computeTargetSizeBounds(ObstacleScenario{});  // D 3.5, R 0.15, e 0.5, M 0.38
  EXPECT_NEAR(b.distance_min, 0.765, 1e-12);
  EXPECT_NEAR(b.distance_max, 3.425, 1e-12);
  EXPECT_NEAR(b.theta_max / kDeg, 11.253, 5e-4);  // Table A1
  EXPECT_NEAR(b.c2, 0.062, 5e-4);                 // Table A1
  EXPECT_NEAR(b.theta_min / kDeg, 2.510, 5e-4);   // (A1)-(A2) consistently; Table A1 prints 6.360
  EXPECT_NEAR(b.c1, 0.0139, 5e-5);                // Table A1 prints 0.035
}

TEST(TargetSizeBounds, PublishedLowerBoundOnlyFollowsWithTheRobotSizeInTheNumerator) {
  // Table A1's 6.360 deg = 2 asin(M / (2D - R)), i.e. (A3) with M where R belongs; c1 = 0.035 follows.
  const ObstacleScenario s;
  const double published = 2.0 * std::asin(s.robot_size / (2.0 * s.max_range - s.obstacle_diameter));
  EXPECT_NEAR(published / kDeg, 6.360, 5e-4);
  EXPECT_NEAR(published / (181.0 * kDeg), 0.035, 5e-4);
  EXPECT_GT(std::abs(computeTargetSizeBounds(s).theta_min - published), 3.0 * kDeg);
}

TEST(TargetSizeBounds, RejectsImpossibleScenarios) {
  ObstacleScenario s;
  s.max_range = 0.5;  // closer than M/2 + R + e
  EXPECT_THROW(computeTargetSizeBounds(s), std::invalid_argument);
  s = ObstacleScenario{};
  s.obstacle_diameter = 0.0;
  EXPECT_THROW(computeTargetSizeBounds(s), std::invalid_argument);
  s = ObstacleScenario{};
  s.beam_count = 0;
  EXPECT_THROW(computeTargetSizeBounds(s), std::invalid_argument);
}

// --- Segmentation, Eqs. (5)-(9) ------------------------------------------------------------------------

TEST(Segmentation, AdaptiveThresholdIsEq9) {
  // r sin(dphi) / sin(lambda - dphi) + sigma = sin 1 / sin 9 + 0.01 at r = 1 m.
  EXPECT_NEAR(adaptiveBreakpointThreshold(1.0, 1.0 * kDeg, 10.0 * kDeg, 0.01), 0.121564, 1e-6);
  EXPECT_NEAR(adaptiveBreakpointThreshold(2.0, 1.0 * kDeg, 10.0 * kDeg, 0.0), 2.0 * 0.111564, 1e-6);
}

TEST(Segmentation, JumpsAndBeamsWithoutReturnBreakSegments) {
  const ScanSegmentation s = segmentOf({1, 1, 1, 1, 2, 2, 2, kNaN, 2, 2});
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[0].first, 0u);
  EXPECT_EQ(s.segments[0].last, 3u);
  EXPECT_EQ(s.segments[1].first, 4u);
  EXPECT_EQ(s.segments[1].last, 6u);
  EXPECT_EQ(s.segments[2].first, 8u);
  EXPECT_EQ(s.segments[2].last, 9u);
  const std::vector<std::uint8_t> expected{0, 0, 0, 1, 1, 0, 1, 0, 1, 0};
  EXPECT_EQ(s.breakpoint, expected);
  EXPECT_EQ(s.segment_index[7], -1);
  EXPECT_EQ(s.segment_index[5], 1);
}

TEST(Segmentation, ThreeConsecutiveBreakpointsMakeTheMiddleOneAOnePointSegment) {
  const ScanSegmentation s = segmentOf({1, 1, 1, 3, 1, 1, 1});
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[1].first, 3u);
  EXPECT_EQ(s.segments[1].size(), 1u);
  EXPECT_TRUE(s.breakpoint[2] && s.breakpoint[3] && s.breakpoint[4]);
}

TEST(Segmentation, AbdAdaptsToRangeWhereTheFixedDistanceDoesNot) {
  // A wall at 6 m: 1 deg spacing 0.105 m >= D = 0.1 splits every point with Eq. (5); ABD keeps one segment.
  const std::vector<float> far(20, 6.0f);
  SegmentationParameters distance;
  distance.method = SegmentationMethod::kDistance;
  EXPECT_EQ(segmentOf(far).segments.size(), 1u);
  EXPECT_EQ(segmentOf(far, distance).segments.size(), 20u);
  // Near (0.5 m), a 0.08 m step: below D but outside D_max = 0.5 sin 1 / sin 9 + 0.01 = 0.0658 m.
  const std::vector<float> near{0.5f, 0.5f, 0.5f, 0.58f, 0.58f, 0.58f};
  EXPECT_EQ(segmentOf(near).segments.size(), 2u);
  EXPECT_EQ(segmentOf(near, distance).segments.size(), 1u);
}

TEST(Segmentation, RejectsParametersOutOfRange) {
  SegmentationParameters p;
  p.lambda = 0.5 * kDeg;  // not larger than the increment
  EXPECT_THROW(p.validate(1.0 * kDeg), std::invalid_argument);
  p = SegmentationParameters{};
  p.sigma = -0.1;
  EXPECT_THROW(p.validate(1.0 * kDeg), std::invalid_argument);
  EXPECT_NO_THROW(SegmentationParameters{}.validate(1.0 * kDeg));
  EXPECT_EQ(parseSegmentationMethod("distance"), SegmentationMethod::kDistance);
  EXPECT_EQ(parseSegmentationMethod(toString(SegmentationMethod::kAdaptiveBreakpoint)),
            SegmentationMethod::kAdaptiveBreakpoint);
  EXPECT_THROW(parseSegmentationMethod("ransac"), std::invalid_argument);
}

// --- Curvature function, Eqs. (10)-(12) ---------------------------------------------------------------

TEST(CurvatureFunction, MaximumLengthStopsAtACorner) {
  // (0,0) (1,0) (2,0) | (2,1) (2,2), U = 0.1: path 2 < chord 2 + U, but 3 > sqrt(5) + U.
  const ScanPoints p{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}};
  CurvatureFunction c;
  computeCurvatureFunction(p, oneSegment(p.size()), 0.1, c);
  EXPECT_EQ(c.maximum_length, (std::vector<int>{2, 1, 2, 1, 1}));
  EXPECT_NEAR(c.value[0], 0.0, 1e-12);
  EXPECT_NEAR(c.value[1], 0.0, 1e-12);
  EXPECT_NEAR(c.value[2], M_PI / 2, 1e-12);
  EXPECT_NEAR(c.value[3], M_PI / 2, 1e-12);
  EXPECT_NEAR(c.value[4], M_PI / 2, 1e-12);  // g_N = g_{N-1}
  EXPECT_NEAR(c.gradient[0], 0.0, 1e-12);
  EXPECT_NEAR(c.gradient[1], M_PI / 2, 1e-12);  // Eq. (12): g_2 - g_1
  EXPECT_NEAR(c.gradient[4], 0.0, 1e-12);
  EXPECT_NEAR(c.arc_length[4], 4.0, 1e-12);
}

TEST(CurvatureFunction, AllFourQuadrantsAndWrappedGradient) {
  // Heading 170 deg then -170 deg: atan2 keeps the quadrant, the gradient is +20 deg, not -340 deg.
  const Eigen::Vector2d a(std::cos(170 * kDeg), std::sin(170 * kDeg));
  const Eigen::Vector2d b(std::cos(-170 * kDeg), std::sin(-170 * kDeg));
  const ScanPoints p{{0, 0}, a, a + b, a + 2 * b};
  CurvatureFunction c;
  computeCurvatureFunction(p, oneSegment(p.size()), 1e-3, c);
  EXPECT_NEAR(c.value[0], 170 * kDeg, 1e-9);
  EXPECT_NEAR(c.value[1], -170 * kDeg, 1e-9);
  EXPECT_NEAR(c.gradient[0], 20 * kDeg, 1e-9);
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
}

TEST(CurvatureFunction, FlaggedBeamsGetTheFullFunctionsValuesAndNothingElse) {
  // A wavy wall of 60 points in two segments; beams flagged here and there, the last of a segment among them.
  ScanPoints p;
  for (int i = 0; i < 60; ++i) p.emplace_back(0.1 * i, 0.05 * std::sin(0.7 * i) + (i >= 30 ? 1.0 : 0.0));
  ScanSegmentation s;
  s.segments = {{0, 29}, {30, 59}};
  s.segment_index.resize(60);
  for (int i = 0; i < 60; ++i) s.segment_index[i] = i < 30 ? 0 : 1;
  CurvatureFunction full, part;
  computeCurvatureFunction(p, s, 0.01, full);
  std::vector<std::uint8_t> flags(60, 0);
  for (const int i : {3, 4, 17, 29, 41}) flags[i] = 1;
  computeCurvatureFunction(p, s, 0.01, part, &flags);
  for (std::size_t i = 0; i < 60; ++i) {
    if (flags[i]) {
      EXPECT_EQ(part.value[i], full.value[i]) << "beam " << i;
      EXPECT_EQ(part.maximum_length[i], full.maximum_length[i]) << "beam " << i;
    } else if (i != 28) {  // 28 serves g_29 = g_28
      EXPECT_TRUE(std::isnan(part.value[i])) << "beam " << i;
    }
    EXPECT_EQ(part.arc_length[i], full.arc_length[i]) << "beam " << i;
  }
  flags.pop_back();
  EXPECT_THROW(computeCurvatureFunction(p, s, 0.01, part, &flags), std::invalid_argument);
}

TEST(CurvatureFunction, DirectionAngleMatchesAtan2) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const Eigen::Vector2d v(u(rng) * std::pow(10.0, 3 * u(rng)), u(rng) * std::pow(10.0, 3 * u(rng)));
    worst = std::max(worst, std::abs(directionAngle(v) - std::atan2(v.y(), v.x())));
  }
  EXPECT_LT(worst, 1e-15 * 4);
  EXPECT_DOUBLE_EQ(directionAngle({-1.0, 0.0}), M_PI);
  EXPECT_DOUBLE_EQ(directionAngle({0.0, -2.0}), -M_PI / 2);
  EXPECT_DOUBLE_EQ(directionAngle({1.0, 1.0}), M_PI / 4);
  EXPECT_EQ(directionAngle({0.0, 0.0}), 0.0);
}

TEST(CurvatureFunction, NeverCrossesASegmentAndLeavesOnePointSegmentsUndefined) {
  const ScanSegmentation s = segmentOf({1, 1, 1, 3, 1, 1, 1});
  const PolarScan scan = scanOf({1, 1, 1, 3, 1, 1, 1});
  ScanPoints p;
  toScanPoints(scan, p);
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.02, c);
  EXPECT_LE(c.maximum_length[1], 1);  // from beam 1 the chain may reach beam 2, never the far point
  EXPECT_EQ(c.maximum_length[3], 0);
  EXPECT_TRUE(std::isnan(c.value[3]));
  EXPECT_EQ(c.gradient[2], 0.0);  // last point of its segment
  EXPECT_THROW(computeCurvatureFunction(p, s, 0.0, c), std::invalid_argument);
}

// --- Restoration targets, Eqs. (13)-(14), Table 3 -----------------------------------------------------

TEST(RestorationTargets, SizeRuleEq13) {
  ScanSegmentation s;
  s.segments = {{0, 9}, {10, 11}, {12, 14}, {15, 19}, {20, 25}, {26, 99}};  // l = 10, 2, 3, 5, 6, 74
  CurvatureFunction c;
  c.gradient.assign(100, 0.0);
  TargetParameters p;
  p.c1 = 0.03;  // 3 points
  p.c2 = 0.05;  // 5 points
  std::vector<RestorationTarget> t;
  findRestorationTargets(s, c, 100, p, t);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].first, 12u);
  EXPECT_EQ(t[0].last, 14u);
  EXPECT_EQ(t[1].first, 15u);
  EXPECT_EQ(t[1].last, 19u);
  EXPECT_EQ(t[0].reason, TargetReason::kSegmentSize);
}

TEST(RestorationTargets, GradientRunsInsideOtherSegments) {
  ScanSegmentation s;
  s.segments = {{0, 99}};
  CurvatureFunction c;
  c.gradient.assign(100, 0.0);
  c.gradient[20] = 40 * kDeg;   // opens: point 20 is still static
  c.gradient[25] = -35 * kDeg;  // closes: point 26 is static again -> 21..25
  c.gradient[40] = 31 * kDeg;   // a turn spread over two points opens after its first index
  c.gradient[41] = 45 * kDeg;
  c.gradient[45] = 50 * kDeg;   // a closing cluster closes at its last index -> 41..46
  c.gradient[46] = 90 * kDeg;
  c.gradient[60] = 29 * kDeg;   // below p
  c.gradient[70] = 90 * kDeg;   // opens, never closed in this segment: dropped
  std::vector<RestorationTarget> t;
  findRestorationTargets(s, c, 100, TargetParameters{}, t);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].first, 21u);
  EXPECT_EQ(t[0].last, 25u);
  EXPECT_EQ(t[0].reason, TargetReason::kCurvatureGradient);
  EXPECT_EQ(t[1].first, 41u);
  EXPECT_EQ(t[1].last, 46u);
}

TEST(RestorationTargets, GradientRunsWiderThanC2NAreStaticStructure) {
  ScanSegmentation s;
  s.segments = {{0, 99}};
  CurvatureFunction c;
  c.gradient.assign(100, 0.0);
  c.gradient[10] = 90 * kDeg;   // a corner ...
  c.gradient[50] = 90 * kDeg;   // ... and the next one: 11..50 is 40 points > c2 N = 6.2, not a target;
  c.gradient[55] = -60 * kDeg;  // this corner opens the next run, closed here: 51..55 (5 points)
  TargetParameters p;
  std::vector<RestorationTarget> t;
  findRestorationTargets(s, c, 100, p, t);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 51u);
  EXPECT_EQ(t[0].last, 55u);
  p.c2 = 0.4;  // 40 points fit: the wall between the corners becomes the target
  findRestorationTargets(s, c, 100, p, t);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 11u);
  EXPECT_EQ(t[0].last, 50u);
}

TEST(RestorationTargets, FlagDoesNotCarryOverIntoTheNextSegment) {
  ScanSegmentation s;
  s.segments = {{0, 49}, {50, 99}};
  CurvatureFunction c;
  c.gradient.assign(100, 0.0);
  c.gradient[30] = 60 * kDeg;  // opened in segment 0, which ends before a closing peak
  c.gradient[60] = 60 * kDeg;  // opens in segment 1
  c.gradient[65] = 60 * kDeg;  // closes it
  std::vector<RestorationTarget> t;
  findRestorationTargets(s, c, 100, TargetParameters{}, t);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 61u);
  EXPECT_EQ(t[0].last, 65u);
}

TEST(RestorationTargets, RejectsParametersOutOfRange) {
  TargetParameters p;
  p.c1 = 0.1;  // > c2
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = TargetParameters{};
  p.gradient_threshold = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_STREQ(toString(TargetReason::kCurvatureGradient), "gradient");
}

// --- Interpolation, Eqs. (15)-(22) ---------------------------------------------------------------------

TEST(Interpolation, ParseAndPrint) {
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kNearest, Interpolation::kPolynomial,
                          Interpolation::kCartesian})
    EXPECT_EQ(parseInterpolation(toString(i)), i);
  EXPECT_STREQ(toString(Interpolation::kPolynomial), "polynomial");
  EXPECT_THROW(parseInterpolation("spline"), std::invalid_argument);
}

TEST(Interpolation, LinearCurvatureEq15) {
  // The paper's places, is - 1 = 4 and ie + 1 = 8: four gaps from beam 4 to beam 8.
  const CurvatureSample left{0.0, 4.0};
  const CurvatureSample right{0.4, 8.0};
  EXPECT_NEAR(linearCurvature(left, right, 5.0), 0.1, 1e-12);
  EXPECT_NEAR(linearCurvature(left, right, 6.0), 0.2, 1e-12);
  EXPECT_NEAR(linearCurvature(left, right, 7.5), 0.35, 1e-12);  // a step's middle
  // Places at the chords' middles, 2 and 12: a tenth of the turn per beam.
  EXPECT_NEAR(linearCurvature({0.0, 2.0}, {1.0, 12.0}, 4.5), 0.25, 1e-12);
  // The shorter turn across +-pi: halfway between 170 and -170 deg is 180 deg.
  EXPECT_NEAR(std::abs(linearCurvature({170 * kDeg, 4.0}, {-170 * kDeg, 8.0}, 6.0)), M_PI, 1e-12);
}

TEST(CurvatureFunction, SamplesSitAtTheMiddleOfTheirChords) {
  // A straight segment of 9 points, then a one-point segment: v_i reaches the segment's end.
  ScanPoints p;
  for (int i = 0; i < 9; ++i) p.emplace_back(1.0, 0.1 * i);
  p.emplace_back(5.0, 0.0);
  ScanSegmentation s;
  s.segments = {{0, 8}, {9, 9}};
  s.breakpoint.assign(p.size(), 0);
  s.segment_index = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.01, c);
  const CurvatureSample forward = forwardCurvature(s, c, 2);  // chord 2..8
  EXPECT_NEAR(forward.value, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(forward.position, 5.0);
  EXPECT_DOUBLE_EQ(forwardCurvature(s, c, 8).position, 7.5);  // g_N = g_{N-1}: chord 7..8
  const CurvatureSample backward = backwardCurvature(p, s, c, 0.01, 6);  // chord 0..6
  EXPECT_NEAR(backward.value, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(backward.position, 3.0);
  EXPECT_TRUE(std::isnan(backwardCurvature(p, s, c, 0.01, 0).value));  // first of its segment
  EXPECT_TRUE(std::isnan(forwardCurvature(s, c, 9).value));             // one-point segment
}

TEST(Interpolation, NearestCurvatureSplitsTheRunInHalves) {
  // l = 3 targets, 4 steps: two take g_left, two g_right.
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 0, 3), 1.0);
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 1, 3), 1.0);
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 2, 3), 2.0);
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 3, 3), 2.0);
  // l = 2, 3 steps: the middle step, equally near both anchors, goes left.
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 1, 2), 1.0);
  EXPECT_EQ(nearestCurvature(1.0, 2.0, 2, 2), 2.0);
}

TEST(Interpolation, CubicThroughFourSamplesEq20) {
  const auto cubic = [](double t) { return 0.5 * t * t * t - t * t + 2.0 * t + 3.0; };
  const Eigen::Vector4d t(-1.0, 0.0, 4.0, 5.0);
  const Eigen::Vector4d g(cubic(-1), cubic(0), cubic(4), cubic(5));
  const Eigen::Vector4d a = fitCubic(t, g);
  EXPECT_NEAR(a[0], 0.5, 1e-9);
  EXPECT_NEAR(a[1], -1.0, 1e-9);
  EXPECT_NEAR(a[2], 2.0, 1e-9);
  EXPECT_NEAR(a[3], 3.0, 1e-9);
}

TEST(Interpolation, CartesianEq21And22) {
  const Eigen::Vector2d p = cartesianLinear({0, 0}, {4, 2}, 2, 1, 3);  // halfway from beam 0 to beam 4
  EXPECT_NEAR(p.x(), 2.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
}

TEST(Interpolation, StraightChainLandsOnTheRightNeighbour) {
  // d = 4 over l + 1 = 4 gaps: steps of 1 (the paper's d / l_d = 4/3 would end beam ie on beam ie+1).
  const Eigen::Vector2d directions[4] = {{1, 0}, {1, 0}, {1, 0}, {1, 0}};
  Eigen::Vector2d out[3];
  EXPECT_NEAR(reconstructChain({0, 0}, {4, 0}, directions, 3, out), 0.0, 1e-12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out[k].x(), k + 1.0, 1e-12);
    EXPECT_NEAR(out[k].y(), 0.0, 1e-12);
  }
}

TEST(Interpolation, CurvedChainIsClosedOntoTheRightNeighbour) {
  // d = 2, one point, step 1: 45 deg up then 45 deg down ends at (sqrt 2, 0), 2 - sqrt 2 short; the
  // similarity about the left point scales by sqrt 2 and puts the point at (1, 1).
  const Eigen::Vector2d directions[2] = {{M_SQRT1_2, M_SQRT1_2}, {M_SQRT1_2, -M_SQRT1_2}};
  Eigen::Vector2d out[1];
  EXPECT_NEAR(reconstructChain({0, 0}, {2, 0}, directions, 1, out), 2.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(out[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(out[0].y(), 1.0, 1e-12);
}

TEST(Interpolation, PolynomialFallsBackToLinearWithoutTwoNeighboursEachSide) {
  // Beams 0..5 in one segment on the line y = 1; targets 1..3; beam 0 has no beam -1 beside it.
  ScanPoints p;
  for (int i = 0; i < 6; ++i) p.emplace_back(i, 1.0);
  const ScanSegmentation s = oneSegment(p.size());
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.01, c);
  const std::vector<std::uint8_t> target{0, 1, 1, 1, 0, 0};
  const RunContext context{p, c, s, target, 0.01, 0.5};
  std::vector<Eigen::Vector2d> scratch;
  Eigen::Vector2d out[3];
  const RunRestoration r = restoreRun(context, 1, 3, Interpolation::kPolynomial, scratch, out);
  EXPECT_EQ(r.used, Interpolation::kLinear);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out[k].x(), k + 1.0, 1e-9);
    EXPECT_NEAR(out[k].y(), 1.0, 1e-9);
  }
}

TEST(Interpolation, PolynomialFollowsACubicCurvatureFunction) {
  // On a straight line with two neighbours each side the cubic is flat: the points return to the line.
  ScanPoints p;
  for (int i = 0; i < 9; ++i) p.emplace_back(1.0, 0.1 * i);
  const ScanSegmentation s = oneSegment(p.size());
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.01, c);
  const std::vector<std::uint8_t> target{0, 0, 0, 1, 1, 1, 0, 0, 0};
  const RunContext context{p, c, s, target, 0.01, 0.5};
  std::vector<Eigen::Vector2d> scratch;
  Eigen::Vector2d out[3];
  const RunRestoration r = restoreRun(context, 3, 5, Interpolation::kPolynomial, scratch, out);
  EXPECT_EQ(r.used, Interpolation::kPolynomial);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out[k].x(), 1.0, 1e-9);
    EXPECT_NEAR(out[k].y(), 0.1 * (k + 3), 1e-9);
  }
}

TEST(Interpolation, PolynomialFallsBackToLinearWhenTwoSamplesShareTheirPlace) {
  // ie + 2 is the last point of its segment: g_N = g_{N-1} takes the chord of ie + 1, so both right-hand
  // samples sit at the same place and Eq. (20) has no unique cubic. The run falls back to the line of
  // Eq. (15), and every point stays finite and on the line y = 1.
  ScanPoints p;
  for (int i = 0; i < 9; ++i) p.emplace_back(i, 1.0);
  const ScanSegmentation s = oneSegment(p.size());
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.01, c);
  ASSERT_EQ(forwardCurvature(s, c, 7).position, forwardCurvature(s, c, 8).position);
  const std::vector<std::uint8_t> target{0, 0, 0, 0, 1, 1, 1, 0, 0};
  const RunContext context{p, c, s, target, 0.01, 0.5};
  std::vector<Eigen::Vector2d> scratch;
  Eigen::Vector2d out[3];
  const RunRestoration r = restoreRun(context, 4, 6, Interpolation::kPolynomial, scratch, out);
  EXPECT_EQ(r.used, Interpolation::kLinear);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out[k].x(), k + 4.0, 1e-9);
    EXPECT_NEAR(out[k].y(), 1.0, 1e-9);
  }
}

TEST(Interpolation, ChainFromTwoDifferentSurfacesFallsBackToCartesian) {
  // Left surface runs along +x to (2, 0); the right one leaves (3, 0) at ~153 deg: the linear chain
  // from 0 to 153 deg curls up and misses (3, 0) by more than d / 2.
  const ScanPoints p{{0, 0}, {1, 0}, {2, 0}, {2.3, 0.2}, {2.6, 0.2}, {3, 0}, {2, 0.5}, {1, 1}};
  ScanSegmentation s;
  s.segments = {{0, 2}, {3, 4}, {5, 7}};
  s.breakpoint.assign(p.size(), 0);
  s.segment_index = {0, 0, 0, 1, 1, 2, 2, 2};
  CurvatureFunction c;
  computeCurvatureFunction(p, s, 0.01, c);
  const std::vector<std::uint8_t> target{0, 0, 0, 1, 1, 0, 0, 0};
  const RunContext context{p, c, s, target, 0.01, 0.5};
  std::vector<Eigen::Vector2d> scratch;
  Eigen::Vector2d out[2];
  const RunRestoration r = restoreRun(context, 3, 4, Interpolation::kLinear, scratch, out);
  EXPECT_GT(r.closure_error, 0.5);
  EXPECT_EQ(r.used, Interpolation::kCartesian);
  EXPECT_NEAR(out[0].x(), 2.0 + 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(out[1].y(), 0.0, 1e-12);
}

// --- Bearing resampling ----------------------------------------------------------------------------------

Eigen::Vector2d dir(double bearing) { return {std::cos(bearing), std::sin(bearing)}; }

TEST(BearingResampling, NearestCrossingOfTheRay) {
  const Eigen::Vector2d line[2] = {{1, -1}, {1, 1}};
  double r = 0.0;
  ASSERT_TRUE(intersectRayWithPolyline(dir(0.0), line, 2, r));
  EXPECT_NEAR(r, 1.0, 1e-12);
  ASSERT_TRUE(intersectRayWithPolyline(dir(M_PI / 4), line, 2, r));
  EXPECT_NEAR(r, std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(intersectRayWithPolyline(dir(M_PI / 2), line, 2, r));
  EXPECT_FALSE(intersectRayWithPolyline(dir(M_PI), line, 2, r));  // behind the sensor
  const Eigen::Vector2d folded[4] = {{2, -1}, {2, 1}, {1, 1}, {1, -1}};
  ASSERT_TRUE(intersectRayWithPolyline(dir(0.0), folded, 4, r));
  EXPECT_NEAR(r, 1.0, 1e-12);
}

}  // namespace
}  // namespace polarscan
