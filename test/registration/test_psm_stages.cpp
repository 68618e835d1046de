// Each stage of Polar Scan Matching on inputs with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>
#include <polarscan/registration/psm_config.h>
#include <polarscan/registration/psm_covariance.h>
#include <polarscan/registration/psm_orientation_step.h>
#include <polarscan/registration/psm_translation_step.h>

#include "psm_scenes.h"

using namespace polarscan;
using namespace polarscan::test;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

/** The LMS200 reference preprocessing, with its 10 m range cap. */
PsmPreprocessingConfig lms200Preprocessing() {
  PsmConfig config;
  config.preprocessing.reference_range_cap = true;
  return resolvePsmConfig(config, ScanGeometry::centered(181, M_PI), std::nullopt).preprocessing;
}

PreprocessedScan preprocessed(const Scene& scene, const Pose2& pose, int median_window = 5) {
  PsmPreprocessingConfig config = lms200Preprocessing();
  config.median_window = median_window;
  PreprocessedScan out;
  preprocessScan(simulation::castScan(scene, pose, simulation::RangeSensor()), config, out);
  return out;
}

/** A preprocessed scan made of the given ranges on a 181-beam grid (no filter). */
PreprocessedScan fromRanges(const std::vector<float>& ranges, const ScanGeometry& geometry) {
  PolarScan raw;
  raw.geometry = geometry;
  raw.ranges = ranges;
  PsmPreprocessingConfig config = lms200Preprocessing();
  config.median_window = 1;
  PreprocessedScan out;
  preprocessScan(raw, config, out);
  return out;
}

/** A reference scan with its beam table and normals, and the resampling of a current scan onto it. */
struct ReferenceStage {
  PreprocessedScan scan;
  BeamTable beams;
  std::vector<Eigen::Vector2f> normals;

  explicit ReferenceStage(PreprocessedScan reference) : scan(std::move(reference)) {
    beams.build(scan.geometry);
    estimateSurfaceNormals(scan, beams, 0.5, normals);
  }
  ResampledScan resample(const PreprocessedScan& current, const Eigen::Vector3d& pose) const {
    BeamTable current_beams;
    current_beams.build(current.geometry);
    ProjectedScan projected;
    ResampledScan resampled;
    projectScan(current, current_beams, pose, scan.geometry, projected);
    resampleScan(current, projected, scan.geometry, resampled);
    return resampled;
  }
};

}  // namespace

// --- preprocessing --------------------------------------------------------------------------------

TEST(PsmPreprocessing, MedianFilterRemovesNarrowObjectsAndRepeatsEnds) {
  std::vector<float> out;
  medianFilterRanges({3, 3, 1, 3, 3, 3, 1, 1, 3, 3}, 5, out);
  const std::vector<float> expected{3, 3, 3, 3, 3, 3, 3, 3, 3, 3};  // one- and two-beam objects vanish
  EXPECT_EQ(out, expected);
  medianFilterRanges({1, 2, 3, 4, 5}, 5, out);
  EXPECT_EQ(out, (std::vector<float>{1, 2, 3, 4, 5}));  // ends repeated: a ramp is kept
  medianFilterRanges({kNaN, kNaN, 2, kNaN, kNaN}, 5, out);
  for (float r : out) EXPECT_TRUE(std::isnan(r));  // a lone return among no-returns is dropped
  medianFilterRanges({2, 2, kNaN, 2, 2}, 5, out);
  EXPECT_FLOAT_EQ(out[2], 2.0f);  // a lone dropout is filled
  medianFilterRanges({1, 5, 2}, 1, out);
  EXPECT_EQ(out, (std::vector<float>{1, 5, 2}));  // window 1 is off
}

TEST(PsmPreprocessing, MedianOfFiveIsTheMiddleValue) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(0.1f, 10.0f);
  std::vector<float> in(500), out;
  for (float& r : in) r = uniform(rng);
  for (std::size_t i = 0; i < in.size(); i += 37) in[i] = kNaN;
  medianFilterRanges(in, 5, out);
  for (long i = 0; i < static_cast<long>(in.size()); ++i) {
    std::vector<float> w;
    for (long k = i - 2; k <= i + 2; ++k) {
      const float r = in[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(in.size()) - 1))];
      w.push_back(std::isfinite(r) ? r : std::numeric_limits<float>::infinity());
    }
    std::sort(w.begin(), w.end());
    if (std::isfinite(w[2]))
      EXPECT_EQ(out[static_cast<std::size_t>(i)], w[2]) << i;
    else
      EXPECT_TRUE(std::isnan(out[static_cast<std::size_t>(i)])) << i;  // mostly no return: no return
  }
}

TEST(PsmPreprocessing, SegmentsBreakAtJumpsButFollowGrazingWalls) {
  std::vector<int> seg;
  const std::vector<std::uint8_t> all(6, 1);
  segmentRanges({1, 1, 1, 3, 3, 3}, all, 0.2, seg);
  EXPECT_EQ(seg[0], seg[2]);
  EXPECT_EQ(seg[3], seg[5]);
  EXPECT_NE(seg[0], seg[3]);
  EXPECT_NE(seg[0], 0);
  // Growing steps of a wall seen at grazing incidence stay one segment (extrapolation within 0.2 m).
  segmentRanges({1.0f, 1.15f, 1.35f, 1.58f, 1.84f, 2.12f}, all, 0.2, seg);
  for (int s : seg) EXPECT_EQ(s, seg[0]);
  // A single point between jumps is segment 0; an invalid reading breaks a segment.
  segmentRanges({1, 1, 3, 1, 1, 1}, all, 0.2, seg);
  EXPECT_EQ(seg[2], 0);
  EXPECT_NE(seg[1], seg[3]);
  segmentRanges({1, 1, 1, 1, 1, 1}, {1, 1, 0, 1, 1, 1}, 0.2, seg);
  EXPECT_EQ(seg[2], 0);
  EXPECT_NE(seg[1], seg[3]);
}

TEST(PsmPreprocessing, RangeLimitsFlagReadings) {
  std::vector<float> ranges(181, 2.0f);
  ranges[50] = 0.05f;  // below range_min (after a window-1 filter)
  ranges[60] = 12.0f;  // beyond the LMS200's 10 m
  ranges[70] = kNaN;
  const PreprocessedScan scan = fromRanges(ranges, ScanGeometry::centered(181, M_PI));
  EXPECT_EQ(scan.valid[50], 0);
  EXPECT_EQ(scan.valid[60], 0);
  EXPECT_EQ(scan.valid[70], 0);
  EXPECT_EQ(scan.valid[80], 1);
  EXPECT_EQ(scan.valid_count, 178u);
  EXPECT_EQ(scan.segment[50], 0);
}

// --- projection, Eqs. (1)-(2) ---------------------------------------------------------------------

TEST(PsmProjection, FastAtan2MatchesStdAtan2) {
  double worst = 0.0;
  for (int i = 0; i < 3600; ++i) {
    const double a = -M_PI + (i + 0.5) * (2 * M_PI / 3600);
    for (double r : {0.01, 1.0, 30.0}) {
      const float y = static_cast<float>(r * std::sin(a)), x = static_cast<float>(r * std::cos(a));
      worst = std::max(worst, std::abs(angleDiff(fastAtan2(y, x), std::atan2(y, x))));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(PsmProjection, MovesReadingsIntoTheReferenceFrame) {
  const ScanGeometry grid = ScanGeometry::centered(181, M_PI);
  std::vector<float> ranges(181, kNaN);
  ranges[90] = 2.0f;  // bearing 0
  ranges[91] = 2.0f;  // bearing 1 deg (a segment of two)
  const PreprocessedScan current = fromRanges(ranges, grid);
  BeamTable beams;
  beams.build(grid);
  ProjectedScan projected;
  // Current sensor at (1, 0) facing +y: its bearing-0 reading lies at (1, 2) in the reference frame.
  projectScan(current, beams, Eigen::Vector3d(1.0, 0.0, M_PI / 2), grid, projected);
  EXPECT_NEAR(projected.range[90], std::sqrt(5.0), 1e-5);
  const double bearing = std::atan2(2.0, 1.0);
  EXPECT_NEAR(projected.index[90], (bearing - grid.angle_min) / grid.angle_increment, 1e-4);
  const double b91 = std::atan2(2.0 * std::cos(deg(1)), 1.0 - 2.0 * std::sin(deg(1)));
  EXPECT_NEAR(projected.index[91], (b91 - grid.angle_min) / grid.angle_increment, 1e-4);
}

TEST(PsmProjection, BlindSectorCutKeepsTheFieldOfViewContinuous) {
  // 270 deg grid: a reading straight behind the reference sensor lands outside [0, N - 1], never inside.
  const ScanGeometry grid = ScanGeometry::centered(1081, deg(270));
  std::vector<float> ranges(1081, kNaN);
  ranges[540] = 1.0f;
  ranges[541] = 1.0f;
  const PreprocessedScan current = fromRanges(ranges, grid);
  BeamTable beams;
  beams.build(grid);
  ProjectedScan projected;
  projectScan(current, beams, Eigen::Vector3d(0, 0, M_PI), grid, projected);
  EXPECT_TRUE(projected.index[540] < 0 || projected.index[540] > 1080);
  projectScan(current, beams, Eigen::Vector3d(0, 0, deg(130)), grid, projected);
  EXPECT_NEAR(projected.index[540], 540 + 130 / 0.25, 1e-2);
}

// --- resampling -----------------------------------------------------------------------------------

TEST(PsmResampling, IdentityReproducesTheScan) {
  const PreprocessedScan scan = preprocessed(room(), {0, 0, 0}, 1);
  const ResampledScan resampled = ReferenceStage(scan).resample(scan, Eigen::Vector3d::Zero());
  for (std::size_t j = 0; j < scan.range.size(); ++j) {
    if (scan.segment[j] == 0) continue;
    EXPECT_EQ(resampled.flags[j], 0) << j;
    EXPECT_NEAR(resampled.range[j], scan.range[j], 1e-4) << j;
  }
}

TEST(PsmResampling, MovedScanMatchesTheReferenceAndNearestWins) {
  // A box in front of a wall; the current sensor stands 0.6 m to the side, so it sees wall parts that the
  // box hides from the reference. After resampling, the box (nearer) must win on the reference bearings.
  Scene scene;
  scene.walls.push_back({{4, -6}, {4, 6}});
  addPolygon(scene, {{2, -0.3}, {2.4, -0.3}, {2.4, 0.3}, {2, 0.3}});
  const Pose2 current_pose{0.2, 0.6, deg(3)};
  const PreprocessedScan reference = preprocessed(scene, {0, 0, 0}, 1);
  const ResampledScan resampled = ReferenceStage(reference).resample(
      preprocessed(scene, current_pose, 1), Eigen::Vector3d(current_pose.x, current_pose.y, current_pose.theta));
  std::size_t compared = 0, box_bearings = 0;
  for (std::size_t j = 1; j + 1 < reference.range.size(); ++j) {
    // Skip edges, where either scan changes segment.
    if (reference.segment[j - 1] != reference.segment[j + 1] || reference.segment[j] == 0 ||
        resampled.flags[j - 1] | resampled.flags[j] | resampled.flags[j + 1])
      continue;
    if (std::abs(resampled.range[j - 1] - resampled.range[j + 1]) > 0.2f) continue;
    ++compared;
    EXPECT_NEAR(resampled.range[j], reference.range[j], 0.01) << j;
    if (reference.range[j] < 2.5f) ++box_bearings;
  }
  EXPECT_GT(compared, 60u);
  EXPECT_GT(box_bearings, 5u);
}

TEST(PsmResampling, SurfaceSeenFromBehindIsOccluded) {
  // The current sensor at (2, 0) facing -x sees a wall at x = 1 whose back the reference sensor sees:
  // projected bearings come out in reversed order, so the values are flagged occluded.
  const ScanGeometry grid = ScanGeometry::centered(181, M_PI);
  std::vector<float> ranges(181, kNaN);
  for (int j = 85; j <= 95; ++j) ranges[static_cast<std::size_t>(j)] = static_cast<float>(1.0 / std::cos(deg(j - 90)));
  const PreprocessedScan current = fromRanges(ranges, grid);
  BeamTable beams;
  beams.build(grid);
  ProjectedScan projected;
  ResampledScan resampled;
  projectScan(current, beams, Eigen::Vector3d(2.0, 0.0, M_PI), grid, projected);
  resampleScan(current, projected, grid, resampled);
  for (int j = 86; j <= 94; ++j) {
    EXPECT_EQ(resampled.flags[static_cast<std::size_t>(j)], ResampledScan::kOccluded) << j;
    EXPECT_NEAR(resampled.range[static_cast<std::size_t>(j)], 1.0 / std::cos(deg(j - 90)), 1e-3) << j;
  }
  EXPECT_EQ(resampled.flags[60], ResampledScan::kEmpty);
}

// --- translation step, Eqs. (3)-(4) ---------------------------------------------------------------

TEST(PsmTranslationStep, SolvesTheWeightedLeastSquaresOfEq4) {
  const PreprocessedScan reference = preprocessed(room(), {0, 0, 0});
  BeamTable beams;
  beams.build(reference.geometry);
  // Residuals exactly of the form of Eq. (3): dr_j = cos(phi_j) dx + sin(phi_j) dy.
  const double dx = 0.07, dy = -0.04;
  ResampledScan current;
  current.range.resize(reference.range.size());
  current.flags.assign(reference.range.size(), 0);
  for (std::size_t j = 0; j < reference.range.size(); ++j)
    current.range[j] = reference.range[j] - static_cast<float>(beams.cos[j] * dx + beams.sin[j] * dy);
  ResidualSelection selection;
  const TranslationStep step = estimateTranslation(reference, beams, current, selection);
  EXPECT_EQ(step.used, reference.valid_count);
  EXPECT_NEAR(step.correction.x(), dx, 1e-5);
  EXPECT_NEAR(step.correction.y(), dy, 1e-5);
  EXPECT_GT(step.condition, 0.1);
  // Differences beyond max_error are left out.
  current.range[100] += 5.0f;
  EXPECT_EQ(estimateTranslation(reference, beams, current, selection).used, reference.valid_count - 1);
}

TEST(PsmTranslationStep, WeightsChangeTheAnswerAsEq3Says) {
  // Residuals that no translation explains exactly: Eq. (3)'s form plus a bias of 0.3 m on every fourth
  // bearing (a person, a door). The step must be the weighted least-squares solution with
  // w = C / (dr^2 + C), computed here independently, and differ from the unweighted one by more than the
  // tolerance (so a weight of 1 would fail this test).
  const PreprocessedScan reference = preprocessed(room(), {0, 0, 0});
  BeamTable beams;
  beams.build(reference.geometry);
  const double dx = 0.05, dy = 0.02;
  ResampledScan current;
  current.range.resize(reference.range.size());
  current.flags.assign(reference.range.size(), 0);
  Eigen::Matrix2d weighted_a = Eigen::Matrix2d::Zero(), plain_a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d weighted_b = Eigen::Vector2d::Zero(), plain_b = Eigen::Vector2d::Zero();
  ResidualSelection selection;
  selection.weighting_factor = 0.01;  // C [m^2]: a 0.3 m residual weighs 0.1, an exact one 1
  for (std::size_t j = 0; j < reference.range.size(); ++j) {
    const double dr = beams.cos[j] * dx + beams.sin[j] * dy + (j % 4 == 0 ? 0.3 : 0.0);
    current.range[j] = reference.range[j] - static_cast<float>(dr);
    if (!reference.valid[j]) continue;
    const double used_dr = reference.range[j] - current.range[j];  // as the step sees it, in float
    const Eigen::Vector2d h(beams.cos[j], beams.sin[j]);
    const double w = selection.weighting_factor / (used_dr * used_dr + selection.weighting_factor);
    weighted_a += w * h * h.transpose();
    weighted_b += w * h * used_dr;
    plain_a += h * h.transpose();
    plain_b += h * used_dr;
  }
  const Eigen::Vector2d weighted = weighted_a.ldlt().solve(weighted_b);
  const Eigen::Vector2d plain = plain_a.ldlt().solve(plain_b);
  const TranslationStep step = estimateTranslation(reference, beams, current, selection);
  // Tolerance: float ranges (1e-7 relative on ranges of a few metres) through a well-conditioned 2x2 system.
  EXPECT_NEAR(step.correction.x(), weighted.x(), 1e-5);
  EXPECT_NEAR(step.correction.y(), weighted.y(), 1e-5);
  EXPECT_GT((weighted - plain).norm(), 0.01) << "the bias must move the unweighted solution";
}

TEST(PsmTranslationStep, RobustScaleIsTheMedianAbsoluteResidualTimes1Point4826) {
  // Residuals 0, 0.01, ..., 0.1 m on eleven usable bearings, the rest unusable: the median |dr| is 0.05 m.
  const PreprocessedScan reference = preprocessed(room(), {0, 0, 0});
  BeamTable beams;
  beams.build(reference.geometry);
  TranslationRows rows;
  rows.build(reference, beams, nullptr);
  ResampledScan current;
  current.range.assign(reference.range.size(), 0.0f);
  current.flags.assign(reference.range.size(), ResampledScan::kEmpty);
  std::size_t k = 0;
  for (std::size_t j = 0; j < reference.range.size() && k < 11; ++j) {
    if (!reference.valid[j]) continue;
    current.flags[j] = 0;
    current.range[j] = reference.range[j] - static_cast<float>(0.01 * static_cast<double>(k++));
  }
  ASSERT_EQ(k, 11u);
  std::vector<float> scratch;
  EXPECT_NEAR(robustResidualScale(rows, current, ResidualSelection(), scratch), 1.4826 * 0.05, 1e-6);
  current.flags.assign(reference.range.size(), ResampledScan::kEmpty);
  EXPECT_TRUE(std::isnan(robustResidualScale(rows, current, ResidualSelection(), scratch)));
}

TEST(PsmTranslationStep, SurfaceNormalRowsRecoverATranslationAlongACorridor) {
  // Corridor with end walls, current scan 0.3 m further along: the bearing rows of Eq. (4) under-estimate
  // the along-corridor step, the surface-normal rows get it in one step (up to linearisation).
  const Scene scene = corridorWithEnds();
  const ReferenceStage reference(preprocessed(scene, {0, 0, 0}, 1));
  const ResampledScan resampled = reference.resample(preprocessed(scene, {0.3, 0, 0}, 1), Eigen::Vector3d::Zero());
  const ResidualSelection selection;
  const TranslationStep bearing = estimateTranslation(reference.scan, reference.beams, resampled, selection);
  const TranslationStep normal =
      estimateTranslation(reference.scan, reference.beams, resampled, selection, &reference.normals);
  EXPECT_NEAR(normal.correction.x(), 0.3, 0.03);
  EXPECT_NEAR(normal.correction.y(), 0.0, 0.01);
  EXPECT_GT(bearing.correction.x(), 0.0);
  EXPECT_LT(bearing.correction.x(), 0.5 * 0.3);
}

TEST(PsmTranslationStep, SurfaceNormalRowsLeaveOutReturnsWithoutANormal) {
  // A return without a surface normal (a short segment, an isolated far return) has a range difference that
  // is no distance to a surface: it stays out of the surface-normal system, as it stays out of the
  // covariance. Its range then cannot move the step.
  const Scene scene = corridorWithEnds();
  ReferenceStage reference(preprocessed(scene, {0, 0, 0}, 1));
  for (std::size_t j = 20; j < 40; ++j) reference.normals[j] = Eigen::Vector2f::Zero();
  const ResampledScan clean = reference.resample(preprocessed(scene, {0.1, 0.05, 0}, 1), Eigen::Vector3d::Zero());
  ResampledScan disturbed = clean;
  std::size_t changed = 0;
  for (std::size_t j = 20; j < 40; ++j) {
    if (clean.flags[j] != 0 || !reference.scan.valid[j]) continue;
    disturbed.range[j] += 0.4f;  // within max_error: a bearing row would use it
    ++changed;
  }
  ASSERT_GT(changed, 10u);
  const ResidualSelection selection;
  const TranslationStep a = estimateTranslation(reference.scan, reference.beams, clean, selection, &reference.normals);
  const TranslationStep b =
      estimateTranslation(reference.scan, reference.beams, disturbed, selection, &reference.normals);
  EXPECT_NEAR(a.correction.x(), 0.1, 0.03);
  EXPECT_DOUBLE_EQ(b.correction.x(), a.correction.x());
  EXPECT_DOUBLE_EQ(b.correction.y(), a.correction.y());
  EXPECT_DOUBLE_EQ(b.rotation, a.rotation);
}

// --- orientation step -----------------------------------------------------------------------------

namespace {

MaskedRanges smoothProfile(std::size_t n, double shift) {
  MaskedRanges m;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = static_cast<double>(j) + shift;
    m.range.push_back(static_cast<float>(3.0 + std::sin(x / 6.0) + 0.5 * std::cos(x / 2.5)));
    m.mask.push_back(1.0f);
  }
  return m;
}

void addSlopes(MaskedRanges& m) {
  m.slope.assign(m.range.size(), 0.0f);
  for (std::size_t j = 1; j + 1 < m.range.size(); ++j) m.slope[j] = 0.5f * (m.range[j + 1] - m.range[j - 1]);
}

}  // namespace

TEST(PsmOrientationStep, FindsAWholeBeamShift) {
  MaskedRanges reference = smoothProfile(181, 0.0);
  addSlopes(reference);
  const MaskedRanges current = smoothProfile(181, 7.0);  // current[i] = reference[i + 7]
  OrientationSearchOptions options;
  OrientationScratch errors;
  for (PsmOrientationRefinement r : {PsmOrientationRefinement::kParabola, PsmOrientationRefinement::kLeastSquares}) {
    options.refinement = r;
    const OrientationStep step = searchOrientation(reference, current, options, errors);
    ASSERT_TRUE(step.found);
    EXPECT_NEAR(step.shift, 7.0, r == PsmOrientationRefinement::kParabola ? 0.05 : 1e-3);
    EXPECT_FALSE(step.at_edge);
    EXPECT_NEAR(step.error, 0.0, 1e-6);
  }
}

TEST(PsmOrientationStep, RefinesAFractionalShift) {
  MaskedRanges reference = smoothProfile(181, 0.0);
  addSlopes(reference);
  const MaskedRanges current = smoothProfile(181, -4.3);
  OrientationSearchOptions options;
  OrientationScratch errors;
  options.refinement = PsmOrientationRefinement::kLeastSquares;
  EXPECT_NEAR(searchOrientation(reference, current, options, errors).shift, -4.3, 0.02);
  options.refinement = PsmOrientationRefinement::kParabola;  // the reference: within half a beam
  const double parabola = searchOrientation(reference, current, options, errors).shift;
  EXPECT_NEAR(parabola, -4.3, 0.5);
  EXPECT_NE(parabola, -4.0);
}

TEST(PsmOrientationStep, ReportsEdgeAndMissingOverlap) {
  MaskedRanges reference, current;  // a ramp: e(d) falls all the way to d = 30
  for (int j = 0; j < 181; ++j) {
    reference.range.push_back(1.0f + 0.01f * j);
    current.range.push_back(1.0f + 0.01f * (j + 30));
  }
  reference.mask.assign(181, 1.0f);
  current.mask.assign(181, 1.0f);
  addSlopes(reference);
  OrientationSearchOptions options;
  options.window = 20;
  OrientationScratch errors;
  EXPECT_TRUE(searchOrientation(reference, current, options, errors).at_edge);
  options.window = 40;
  EXPECT_NEAR(searchOrientation(reference, current, options, errors).shift, 30.0, 1e-3);
  options.min_common = 182;  // more than the scan has
  EXPECT_FALSE(searchOrientation(reference, current, options, errors).found);
}

// --- covariance -----------------------------------------------------------------------------------

TEST(PsmCovariance, EqualsSigmaSquaredTimesTheInverseInformationOnAHandWorkedCase) {
  // Four reference points on the walls x = 2 and y = 2 of a corner, seen from the origin:
  //   (2, 0) and (2, 1) with normal (1, 0); (0, 2) and (1, 2) with normal (0, 1).
  // Row of (x, y, theta) for point p on normal n seen along u: (n_x, n_y, n . perp(p)) / (n . u), perp(v) =
  // (-v_y, v_x); n . u = 1 for the first of each pair and 2 / sqrt(5) for the second. By hand:
  //   (1, 0, 0), (0, 1, 0), sqrt(5)/2 (1, 0, -1), sqrt(5)/2 (0, 1, 1), so with unit weights
  //   J^T J = [[2.25, 0, -1.25], [0, 2.25, 1.25], [-1.25, 1.25, 2.5]].
  TranslationRows rows;
  const double px[4] = {2, 2, 0, 1}, py[4] = {0, 1, 2, 2}, nx[4] = {1, 1, 0, 0}, ny[4] = {0, 0, 1, 1};
  rows.has_normals = true;
  for (int j = 0; j < 4; ++j) {
    const double r = std::hypot(px[j], py[j]);
    rows.valid.push_back(1);
    rows.range.push_back(static_cast<float>(r));
    rows.ux.push_back(px[j] / r);
    rows.uy.push_back(py[j] / r);
    rows.px.push_back(px[j]);
    rows.py.push_back(py[j]);
    rows.nx.push_back(nx[j]);
    rows.ny.push_back(ny[j]);
    rows.incidence.push_back((nx[j] * px[j] + ny[j] * py[j]) / r);
    rows.one.push_back(1.0);
    rows.normal_row.push_back(1.0);
  }
  Eigen::Matrix3d information;
  information << 2.25, 0, -1.25, 0, 2.25, 1.25, -1.25, 1.25, 2.5;
  ResampledScan current;
  current.range = rows.range;  // no residual: sigma^2 is the floor's
  current.flags.assign(4, 0);
  const ResidualSelection selection;  // C = 0.49 m^2
  const double floor = 0.01;
  MatchQuality q = evaluateMatch(rows, current, Eigen::Vector3d::Zero(), selection, floor, 0);  // no lags: tau = 1
  ASSERT_EQ(q.used, 4u);
  EXPECT_TRUE(q.covariance.isApprox(floor * floor * information.inverse(), 1e-9)) << q.covariance;
  // Residuals of 0.02 m on every bearing: each weight is w = C / (0.02^2 + C), the information w J^T J, and
  // sigma^2 = dof * sum(w dr^2) / sum(w) with dof = n / (n - 3) = 4, i.e. 4 * 0.02^2 = 1.6e-3 m^2 (above the
  // floor). Ranges are floats: the residual is 0.02 to 1e-7 relative.
  for (float& r : current.range) r -= 0.02f;
  const double dr = rows.range[0] - current.range[0];
  const double w = selection.weighting_factor / (dr * dr + selection.weighting_factor);
  q = evaluateMatch(rows, current, Eigen::Vector3d::Zero(), selection, floor, 0);
  EXPECT_TRUE(q.covariance.isApprox(4.0 * dr * dr * (w * information).inverse(), 1e-5)) << q.covariance;
  // The same residual on all four rows is one error seen four times: with lags, rho_k = (4 - k) / 4 and
  // tau = 1 + 2 (3 + 2 + 1) / 4 = 4 multiplies the covariance.
  q = evaluateMatch(rows, current, Eigen::Vector3d::Zero(), selection, floor, 5);
  EXPECT_NEAR(q.correlation_time, 4.0, 1e-9);
  EXPECT_TRUE(q.covariance.isApprox(4.0 * 4.0 * dr * dr * (w * information).inverse(), 1e-5)) << q.covariance;
}

TEST(PsmCovariance, CorrelationTimeOfWhiteAndOfSmoothedResiduals) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> white(2000), smoothed(2000);
  for (double& r : white) r = noise(rng);
  for (std::size_t j = 0; j < white.size(); ++j)  // a moving sum of 3: rho_1 = 2/3, rho_2 = 1/3, tau = 3
    smoothed[j] = white[j] + white[(j + 1) % white.size()] + white[(j + 2) % white.size()];
  EXPECT_NEAR(residualCorrelationTime(white, 5), 1.0, 0.25);
  EXPECT_NEAR(residualCorrelationTime(smoothed, 5), 3.0, 0.3);
  EXPECT_EQ(residualCorrelationTime(std::vector<double>(10, 0.0), 5), 1.0);
}

TEST(PsmCovariance, CorridorIsWeakAlongItsAxis) {
  const auto quality = [](const Scene& scene) {
    const ReferenceStage reference(preprocessed(scene, {0, 0, 0}));
    return evaluateMatch(reference.scan, reference.beams, reference.normals,
                         reference.resample(reference.scan, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero(),
                         ResidualSelection(), 0.01, 5);
  };
  const MatchQuality roomQ = quality(room());
  const MatchQuality corridorQ = quality(featurelessCorridor());
  EXPECT_GT(roomQ.translation_condition, 0.1);
  EXPECT_LT(corridorQ.translation_condition, 1e-3);
  EXPECT_GT(corridorQ.covariance(0, 0), 1000 * corridorQ.covariance(1, 1));
  EXPECT_LT(roomQ.covariance(0, 0), 1e-4);
  EXPECT_GT(roomQ.covariance.determinant(), 0.0);
  EXPECT_NEAR(roomQ.mean_residual, 0.0, 1e-3);
}

// --- configuration --------------------------------------------------------------------------------

TEST(PsmConfig, PresetsFollowTheGrid) {
  const PsmConfig lms = resolvePsmConfig(PsmConfig(), ScanGeometry::centered(181, M_PI), std::nullopt);
  EXPECT_EQ(lms.matching.orientation_window, 20);
  EXPECT_EQ(lms.matching.min_valid_points, 40u);
  // By default no range cap beyond the data; the reference's caps are one flag away.
  EXPECT_EQ(lms.preprocessing.range_max, std::numeric_limits<double>::infinity());
  PsmConfig reference_cap;
  reference_cap.preprocessing.reference_range_cap = true;
  EXPECT_DOUBLE_EQ(resolvePsmConfig(reference_cap, ScanGeometry::centered(181, M_PI), std::nullopt).preprocessing.range_max,
                   10.0);
  const PsmConfig utm = resolvePsmConfig(reference_cap, ScanGeometry::centered(1081, deg(270)), std::nullopt);
  EXPECT_EQ(utm.matching.orientation_window, 200);
  EXPECT_EQ(utm.matching.min_valid_points, 300u);
  EXPECT_DOUBLE_EQ(utm.preprocessing.range_max, 7.0);
  const PsmConfig urg = psmPreset(SensorModel::kHokuyoUrg04lx, true);
  EXPECT_EQ(urg.matching.orientation_window, 80);
  EXPECT_EQ(urg.matching.min_valid_points, 200u);
  EXPECT_DOUBLE_EQ(urg.preprocessing.range_max, 5.3);
  EXPECT_EQ(psmPreset(SensorModel::kHokuyoUrg04lx).preprocessing.range_max, std::numeric_limits<double>::infinity());
  // An unknown grid (512 beams over 180 deg) scales the LMS200 preset: 20 deg of beams.
  const ScanGeometry odd = ScanGeometry::centered(512, deg(180));
  EXPECT_FALSE(presetModelForGeometry(odd).has_value());
  EXPECT_EQ(resolvePsmConfig(PsmConfig(), odd, std::nullopt).matching.orientation_window, 57);
  // An explicit model wins over the grid, an explicit value over the model.
  PsmConfig mine;
  mine.matching.orientation_window = 33;
  const PsmConfig forced = resolvePsmConfig(mine, ScanGeometry::centered(181, M_PI), SensorModel::kHokuyoUtm30lx);
  EXPECT_EQ(forced.matching.orientation_window, 33);
  EXPECT_EQ(forced.matching.min_valid_points, 300u);
}

TEST(PsmConfig, ValidationNamesTheField) {
  PsmConfig c = psmPreset(SensorModel::kSickLms200_181);
  EXPECT_NO_THROW(validatePsmConfig(c));
  c.preprocessing.median_window = 4;
  try {
    validatePsmConfig(c);
    FAIL() << "median_window 4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("median_window"), std::string::npos);
  }
  c = psmPreset(SensorModel::kSickLms200_181);
  c.matching.weighting_factor = -1;
  EXPECT_THROW(validatePsmConfig(c), std::invalid_argument);
  c = psmPreset(SensorModel::kSickLms200_181);
  c.matching.orientation_refine_window = 50;  // wider than the window
  EXPECT_THROW(validatePsmConfig(c), std::invalid_argument);
}
