// PolarScanMatching end to end on ray-cast scenes: convergence, failures, covariance, PCL integration.
//
// Tolerances: a noise-free match is held to 5 mm / 0.1 deg, PSM's acceptance (the foundation issue):
// least squares over ~150 exact returns leaves only the projection's linear interpolation between beams
// (the chord of 1 deg at 5 m misses the wall by under 0.2 mm) and the stop rule's 1 mm / 0.01 deg
// steps. With 1 cm range noise, 1 cm / 0.25 deg: the fit's own standard error is 1 cm / sqrt(150) ~ 1 mm,
// and the rest is the robust weights' bias on the noisy corners, a few mm.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <pcl/common/transforms.h>
#include <pcl/filters/filter.h>

#include <polarscan/registration/polar_scan_matcher.h>
#include <polarscan/registration/polar_scan_matching.h>

#include "psm_scenes.h"

using namespace polarscan;
using namespace polarscan::test;

namespace {

using Psm = PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct Outcome {
  bool converged = false;
  PsmFailure failure = PsmFailure::kInvalidInput;
  std::string message;
  Pose2 estimate;
  Pose2 truth;
  int iterations = 0;
  Eigen::Matrix3d covariance;
  double translationError() const { return std::hypot(estimate.x - truth.x, estimate.y - truth.y); }
  double rotationError() const { return std::abs(angleDiff(estimate.theta, truth.theta)); }
};

std::ostream& operator<<(std::ostream& os, const Outcome& o) {
  return os << "converged " << o.converged << " (" << psmFailureName(o.failure) << ": " << o.message << ") after "
            << o.iterations << " iterations, estimate " << o.estimate.x << " " << o.estimate.y << " " << o.estimate.theta
            << ", truth " << o.truth.x << " " << o.truth.y << " " << o.truth.theta << ", error "
            << o.translationError() * 1000 << " mm " << o.rotationError() * 180 / M_PI << " deg";
}

struct MatchSetup {
  SensorModel model = SensorModel::kSickLms200_181;
  double noise = 0.0;
  PsmConfig config;  // applied when `configure` is set
  bool configure = false;
};

Outcome runPsm(Psm& psm, const Scene& scene, const Pose2& reference, const Pose2& current, const Pose2& offset,
               const MatchSetup& setup = MatchSetup()) {
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(setup.model, setup.noise);
  std::mt19937 rng(7);
  if (setup.configure) psm.setConfig(setup.config);
  psm.setInputTarget(scanCloud(scene, reference, sensor, &rng));
  psm.setInputSource(scanCloud(scene, current, sensor, &rng));
  Outcome o;
  o.truth = simulation::relativePose(reference, current);
  const Pose2 guess{o.truth.x + offset.x, o.truth.y + offset.y, o.truth.theta + offset.theta};
  Cloud aligned;
  psm.align(aligned, poseMatrix(guess));
  o.converged = psm.hasConverged();
  o.failure = psm.getFailureReason();
  o.message = psm.getFailureMessage();
  o.estimate = matrixPose(psm.getFinalTransformation());
  o.iterations = psm.getResult().iterations;
  o.covariance = psm.getCovariance();
  return o;
}

Outcome runPsm(const Scene& scene, const Pose2& reference, const Pose2& current, const Pose2& offset,
               const MatchSetup& setup = MatchSetup()) {
  Psm psm;
  return runPsm(psm, scene, reference, current, offset, setup);
}

const std::vector<Pose2> kOffsets = {{0.5, 0, 0},      {-0.5, 0, 0},      {0, 0.5, 0},           {0, -0.5, 0},
                                     {0.35, 0.35, 0},  {0, 0, deg(15)},   {0, 0, deg(-15)},      {0.3, -0.3, deg(10)},
                                     {-0.35, 0.35, deg(-15)}};

struct SceneCase {
  const char* name;
  Scene scene;
  Pose2 current;  // the reference sensor is at the origin
};

std::vector<SceneCase> sceneCases() {
  return {{"room", room(), {0.3, 0.2, deg(5)}},
          {"corridor_with_end_walls", corridorWithEnds(), {0.4, 0.1, deg(3)}},
          {"l_junction", lJunction(), {0.5, -0.1, deg(4)}}};
}

}  // namespace

// --- convergence ----------------------------------------------------------------------------------

class PsmConvergence : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(PsmConvergence, RecoversThePoseFromOffsetsUpTo50cmAnd15deg) {
  const SceneCase c = sceneCases()[static_cast<std::size_t>(std::get<0>(GetParam()))];
  MatchSetup setup;
  setup.noise = std::get<1>(GetParam());
  // Noise-free: the 5 mm / 0.1 deg. With 1 cm range noise: 1 cm / 0.25 deg.
  const double max_translation = setup.noise > 0 ? 0.01 : 0.005;
  const double max_rotation = deg(setup.noise > 0 ? 0.25 : 0.1);
  for (const Pose2& offset : kOffsets) {
    const Outcome o = runPsm(c.scene, {0, 0, 0}, c.current, offset, setup);
    EXPECT_TRUE(o.converged) << c.name << ": " << o;
    EXPECT_LT(o.translationError(), max_translation) << c.name << ": " << o;
    EXPECT_LT(o.rotationError(), max_rotation) << c.name << ": " << o;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PsmConvergence,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(0.0, 0.01)),
                         [](const ::testing::TestParamInfo<std::tuple<int, double>>& info) {
                           return std::string(sceneCases()[static_cast<std::size_t>(std::get<0>(info.param))].name) +
                                  (std::get<1>(info.param) > 0 ? "_noise1cm" : "_noisefree");
                         });

TEST(PsmConvergenceVariants, ReferenceRowsAndParabolaConvergeInARoomWithTheirKnownBias) {
  // The reference implementation's Eq. (4) rows and parabolic refinement: converges, but the lopsided
  // orientation error function biases the parabola's vertex. The vertex of a parabola through three
  // samples whose middle one is the smallest lies within half a sample step of it: with 1 deg beams the
  // orientation is held to 0.5 deg, not to the 0.1 deg of the least-squares refinement. That rotation,
  // at the 1-2 m lever of the room's walls about the scans' centre, moves the translation by up to
  // 0.0087 rad x 1.2 m ~ 1 cm: bound 1 cm.
  MatchSetup setup;
  setup.configure = true;
  setup.config.matching.translation_jacobian = PsmTranslationJacobian::kBearing;
  setup.config.matching.orientation_refinement = PsmOrientationRefinement::kParabola;
  for (const Pose2& offset : kOffsets) {
    const Outcome o = runPsm(room(), {0, 0, 0}, {0.3, 0.2, deg(5)}, offset, setup);
    EXPECT_TRUE(o.converged) << o;
    EXPECT_LT(o.translationError(), 0.01) << o;
    EXPECT_LT(o.rotationError(), deg(0.5)) << o;
  }
}

TEST(PsmConvergenceVariants, Utm30lx1081BeamsOver270deg) {
  MatchSetup setup;
  setup.model = SensorModel::kHokuyoUtm30lx;
  for (const Pose2& offset : {Pose2{0.5, 0, 0}, Pose2{0, -0.5, deg(15)}, Pose2{-0.35, 0.35, deg(-15)}}) {
    const Outcome o = runPsm(room(), {0, 0, 0}, {0.3, 0.2, deg(5)}, offset, setup);
    EXPECT_TRUE(o.converged) << o;
    EXPECT_LT(o.translationError(), 0.005) << o;
    EXPECT_LT(o.rotationError(), deg(0.1)) << o;
  }
}

TEST(PsmConvergenceVariants, SourceOnADifferentGridThanTheTarget) {
  const simulation::RangeSensor coarse = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181);
  const simulation::RangeSensor fine = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_361);
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, coarse));
  psm.setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, fine));
  Cloud aligned;
  psm.align(aligned, poseMatrix({0.1, 0.4, deg(-5)}));
  ASSERT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  const Pose2 e = matrixPose(psm.getFinalTransformation());
  EXPECT_NEAR(e.x, 0.3, 0.005);
  EXPECT_NEAR(e.y, 0.2, 0.005);
  EXPECT_NEAR(e.theta, deg(5), deg(0.1));
  EXPECT_EQ(psm.getSourceScanGeometry().beam_count, 361u);
  EXPECT_EQ(psm.getTargetScanGeometry().beam_count, 181u);
}

TEST(PsmConvergenceVariants, CloudsWithoutNaNPlaceholdersGiveTheSameResult) {
  const simulation::RangeSensor sensor;
  Scene scene = room();
  Cloud::Ptr target = scanCloud(scene, {0, 0, 0}, sensor), source = scanCloud(scene, {0.3, 0.2, deg(5)}, sensor);
  // Punch some holes (no returns) so that dropping them changes the layout.
  for (std::size_t i : {10u, 11u, 12u, 100u}) (*source)[i].x = (*source)[i].y = (*source)[i].z = NAN;
  Cloud::Ptr dense_target(new Cloud), dense_source(new Cloud);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(*target, *dense_target, kept);
  pcl::removeNaNFromPointCloud(*source, *dense_source, kept);
  ASSERT_LT(dense_source->size(), source->size());
  Psm a, b;
  a.setInputTarget(target);
  a.setInputSource(source);
  b.setInputTarget(dense_target);
  b.setInputSource(dense_source);
  Cloud out;
  a.align(out, poseMatrix({0.1, 0.1, 0}));
  b.align(out, poseMatrix({0.1, 0.1, 0}));
  ASSERT_TRUE(a.hasConverged());
  ASSERT_TRUE(b.hasConverged()) << b.getFailureMessage();
  EXPECT_TRUE(a.getFinalTransformation().isApprox(b.getFinalTransformation(), 1e-4));
}

// --- failures -------------------------------------------------------------------------------------

TEST(PsmFailures, TooFewValidBearings) {
  const simulation::RangeSensor sensor;
  Cloud::Ptr target = scanCloud(room(), {0, 0, 0}, sensor);
  Cloud::Ptr source = scanCloud(room(), {0.1, 0, 0}, sensor);
  for (std::size_t i = 30; i < source->size(); ++i) (*source)[i].x = (*source)[i].y = (*source)[i].z = NAN;
  Psm psm;
  psm.setInputTarget(target);
  psm.setInputSource(source);
  Cloud out;
  const Eigen::Matrix4f guess = poseMatrix({0.05, 0.02, 0.01});
  psm.align(out, guess);
  EXPECT_FALSE(psm.hasConverged());
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kTooFewValidBearings);
  EXPECT_NE(psm.getFailureMessage().find("current"), std::string::npos) << psm.getFailureMessage();
  EXPECT_TRUE(psm.getFinalTransformation().isApprox(guess));  // the guess is kept
}

TEST(PsmFailures, FeaturelessCorridorIsSingular) {
  for (double noise : {0.0, 0.01}) {
    MatchSetup setup;
    setup.noise = noise;
    const Outcome o = runPsm(featurelessCorridor(), {0, 0, 0}, {0.5, 0.1, deg(2)}, {0.2, 0.05, deg(3)}, setup);
    EXPECT_FALSE(o.converged) << o;
    EXPECT_EQ(o.failure, PsmFailure::kSingularTranslation) << o;
    EXPECT_TRUE(std::isfinite(o.estimate.x) && std::isfinite(o.estimate.y) && std::isfinite(o.estimate.theta)) << o;
  }
}

TEST(PsmFailures, FeaturelessCorridorWithReferenceRowsFailsToo) {
  // Eq. (4)'s rows do not see the singularity; the alternating steps then trade the unobservable
  // along-corridor motion against rotation and drift until a step exceeds max_error (kDiverged), or the
  // final observability test catches it (kSingularTranslation). Either way: no converged result.
  for (double noise : {0.0, 0.01}) {
    MatchSetup setup;
    setup.noise = noise;
    setup.configure = true;
    setup.config.matching.translation_jacobian = PsmTranslationJacobian::kBearing;
    const Outcome o = runPsm(featurelessCorridor(), {0, 0, 0}, {0.5, 0.1, deg(2)}, {0.2, 0.05, deg(3)}, setup);
    EXPECT_FALSE(o.converged) << o;
    EXPECT_TRUE(o.failure == PsmFailure::kSingularTranslation || o.failure == PsmFailure::kDiverged) << o;
  }
}

TEST(PsmFailures, NoOrientationOverlap) {
  // Guess turned by 180 deg: every current reading lands in the reference's blind sector.
  const Outcome o = runPsm(room(), {0, 0, 0}, {0.3, 0.2, deg(5)}, {0, 0, M_PI});
  EXPECT_FALSE(o.converged);
  EXPECT_EQ(o.failure, PsmFailure::kNoOrientationOverlap) << o;
}

TEST(PsmFailures, DivergedWhenTooFewBearingsAgreeWithinMaxError) {
  MatchSetup setup;
  setup.configure = true;
  setup.config.matching.max_error = 0.02;  // 2 cm, while the guess is 0.5 m off
  const Outcome o = runPsm(room(), {0, 0, 0}, {0.3, 0.2, deg(5)}, {0.5, -0.3, 0}, setup);
  EXPECT_FALSE(o.converged);
  EXPECT_EQ(o.failure, PsmFailure::kDiverged) << o;
  EXPECT_NE(o.message.find("max_error"), std::string::npos) << o;
}

TEST(PsmFailures, InvalidCloudIsReportedNotThrown) {
  const simulation::RangeSensor sensor;
  Cloud::Ptr target = scanCloud(room(), {0, 0, 0}, sensor);
  Cloud::Ptr source = scanCloud(room(), {0.1, 0, 0}, sensor);
  std::swap((*source)[20], (*source)[120]);  // bearings no longer monotonic
  Psm psm;
  psm.setInputTarget(target);
  psm.setInputSource(source);
  Cloud out;
  EXPECT_NO_THROW(psm.align(out));
  EXPECT_FALSE(psm.hasConverged());
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_NE(psm.getFailureMessage().find("source cloud"), std::string::npos) << psm.getFailureMessage();
  EXPECT_TRUE(psm.getFinalTransformation().allFinite());
}

TEST(PsmFailures, EmptyCloudGivesAReasonAndNoStaleResult) {
  // Fuzz finding: PCL's setInputSource keeps the previous cloud on an empty one and align() then
  // matched that; with no cloud at all align() returned with hasConverged() stale and no reason.
  const simulation::RangeSensor sensor;
  Psm fresh;
  fresh.setInputTarget(Cloud::Ptr(new Cloud));
  Cloud out;
  EXPECT_NO_THROW(fresh.align(out));
  EXPECT_FALSE(fresh.hasConverged());
  EXPECT_NE(fresh.getFailureMessage().find("target cloud is empty"), std::string::npos) << fresh.getFailureMessage();
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.1, 0, 0}, sensor));
  psm.align(out);
  ASSERT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  psm.setInputSource(Cloud::Ptr(new Cloud));
  psm.align(out);
  EXPECT_FALSE(psm.hasConverged()) << "the previous source must not be matched again";
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_NE(psm.getFailureMessage().find("source cloud is empty"), std::string::npos) << psm.getFailureMessage();
}

TEST(PsmFailures, InvalidParameterAndGuess) {
  const simulation::RangeSensor sensor;
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.1, 0, 0}, sensor));
  Cloud out;
  psm.setMedianWindow(4);
  psm.align(out);
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_NE(psm.getFailureMessage().find("median_window"), std::string::npos) << psm.getFailureMessage();
  psm.setMedianWindow(5);
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  guess(0, 3) = NAN;
  psm.align(out, guess);
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_FALSE(psm.hasConverged());
  EXPECT_TRUE(psm.getFinalTransformation().allFinite());
  psm.align(out);
  EXPECT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kNone);
  EXPECT_TRUE(psm.getFailureMessage().empty());
}

TEST(PsmFailures, MaxIterationsIsAFailureOnlyWhenAskedFor) {
  const simulation::RangeSensor sensor;
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, sensor));
  psm.setMaximumIterations(3);
  Cloud out;
  psm.align(out);
  EXPECT_TRUE(psm.hasConverged());
  EXPECT_EQ(psm.getResult().iterations, 3);
  psm.setFailureAfterMaxIterations(true);
  psm.align(out);
  EXPECT_FALSE(psm.hasConverged());
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kMaxIterations);
}

TEST(PsmFailures, AGridOfTinyIncrementsOverflowsNoWindow) {
  // Fuzz finding: at 1e-13 rad per beam a 0.35 rad motion bound is 3.5e12 beams, which the first orientation
  // window was cast to int from (UBSan: float-cast-overflow; the sanitizer stage runs this test). The
  // windows and the residual correlation's lags are now at most the grid's beams.
  PolarScan scan;
  scan.geometry.angle_min = -0.5;
  scan.geometry.angle_increment = 1e-13;
  scan.geometry.beam_count = 181;
  for (std::size_t i = 0; i < scan.geometry.beam_count; ++i) scan.ranges.push_back(2.0f + 0.01f * static_cast<float>(i % 7));
  PsmConfig config;
  config.matching.max_motion_rotation = 0.35;
  PolarScanMatcher matcher;
  matcher.setConfig(resolvePsmConfig(config, scan.geometry, std::nullopt));
  matcher.setReference(scan);
  const PsmResult r = matcher.match(scan, Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.pose.allFinite());
  EXPECT_TRUE(r.converged || !r.message.empty()) << "a failure says why";
}

// --- covariance -----------------------------------------------------------------------------------

TEST(PsmFailures, MotionBoundFailsAMatchThatEndsFartherFromTheGuess) {
  // The true motion is 0.36 m / 5 deg from the zero guess: within a 0.5 m / 0.2 rad bound the match stands,
  // beyond a 0.3 m bound it fails (a caller then keeps its guess, as the evaluation does).
  const simulation::RangeSensor sensor;
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, sensor));
  Cloud out;
  psm.setMotionBound(0.5, 0.2);
  psm.align(out);
  ASSERT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  EXPECT_NEAR(psm.getResult().pose.x(), 0.3, 0.01);
  psm.setMotionBound(0.3, 0.2);
  psm.align(out);
  EXPECT_FALSE(psm.hasConverged());
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kOutsideMotionBound);
  EXPECT_NE(psm.getFailureMessage().find("motion bound"), std::string::npos) << psm.getFailureMessage();
  psm.setMotionBound(0.5, deg(4));  // the rotation alone is beyond it
  psm.align(out);
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kOutsideMotionBound);
  psm.setMotionBound(-1.0, 0.2);
  psm.align(out);
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_NE(psm.getFailureMessage().find("max_motion_translation"), std::string::npos) << psm.getFailureMessage();
}

/** The iteration at which the stop rule first holds for `stop_count` iterations in a row, rebuilt from the
  * estimates PSM reports after every iteration: |dx| + |dy| of the last translation step under
  * stop_translation and |dtheta| of the last rotation under stop_rotation (the class comment's rule). */
int stopIteration(const std::vector<Eigen::Vector3d>& poses, const PsmMatchingConfig& m, bool alternate) {
  double translation = 0.0, rotation = 0.0;
  int in_a_row = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Eigen::Vector3d d = poses[i] - poses[i - 1];
    const bool orientation_step = i == 1 || (alternate && (i - 1) % 2 == 0);
    if (orientation_step) {
      rotation = std::abs(d.z());
    } else {
      translation = std::abs(d.x()) + std::abs(d.y());
      if (d.z() != 0.0) rotation = std::abs(d.z());
    }
    in_a_row = (translation < m.stop_translation && rotation < m.stop_rotation) ? in_a_row + 1 : 0;
    if (in_a_row >= m.stop_count) return static_cast<int>(i);
  }
  return -1;
}

TEST(PsmSchedule, StopRuleHoldsForStopCountIterationsInARowInBothSchedules) {
  const simulation::RangeSensor sensor;
  const PolarScan reference = simulation::castScan(room(), {0, 0, 0}, sensor);
  const PolarScan current = simulation::castScan(room(), {0.3, 0.2, deg(5)}, sensor);
  for (const bool reference_schedule : {false, true}) {
    std::vector<int> iterations;
    for (const int stop_count : {1, 3, 5}) {
      PsmConfig config = reference_schedule ? referencePsmConfig() : PsmConfig();
      config.matching.stop_count = stop_count;
      config.matching.max_iterations = 60;
      PolarScanMatcher matcher;
      matcher.setConfig(resolvePsmConfig(config, reference.geometry, std::nullopt));
      matcher.setReference(reference);
      std::vector<Eigen::Vector3d> poses{Eigen::Vector3d::Zero()};
      const PsmResult r = matcher.match(current, Eigen::Vector3d::Zero(), [&](const Eigen::Vector3d& p) { poses.push_back(p); });
      ASSERT_TRUE(r.converged) << r.message;
      ASSERT_EQ(static_cast<int>(poses.size()) - 1, r.iterations);
      // The orientation search runs first and then, in the reference schedule, every other iteration.
      EXPECT_EQ(r.iterations, stopIteration(poses, matcher.getConfig().matching, reference_schedule))
          << "stop_count " << stop_count << (reference_schedule ? ", reference schedule" : "");
      iterations.push_back(r.iterations);
    }
    EXPECT_LT(iterations[0], iterations[1]);
    EXPECT_LT(iterations[1], iterations[2]);
  }
}

TEST(PsmCovarianceEstimate, CorridorShowsItsWeakAxis) {
  MatchSetup setup;
  setup.noise = 0.01;
  Psm room_psm, corridor_psm;
  const Outcome r = runPsm(room_psm, room(), {0, 0, 0}, {0.3, 0.2, deg(5)}, {0.1, 0.1, 0}, setup);
  const Outcome c = runPsm(corridor_psm, corridorWithEnds(), {0, 0, 0}, {0.4, 0.1, deg(3)}, {0.1, 0.1, 0}, setup);
  ASSERT_TRUE(r.converged && c.converged);
  for (const Eigen::Matrix3d* m : {&r.covariance, &c.covariance}) {
    EXPECT_TRUE(m->allFinite());
    EXPECT_TRUE(m->isApprox(m->transpose()));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(*m).eigenvalues().minCoeff(), 0.0);
  }
  EXPECT_GT(c.covariance(0, 0), 3.0 * c.covariance(1, 1));  // along the corridor weaker than across
  EXPECT_GT(c.covariance(0, 0), r.covariance(0, 0));
  EXPECT_LT(std::sqrt(r.covariance(0, 0)), 0.01);  // a room pins x to well under a centimetre
  const Outcome f = runPsm(featurelessCorridor(), {0, 0, 0}, {0.5, 0.1, deg(2)}, {0.1, 0.05, 0}, setup);
  EXPECT_GT(f.covariance(0, 0), 1000.0 * f.covariance(1, 1));
}

// --- pcl::Registration integration ----------------------------------------------------------------

TEST(PsmRegistration, OutputIsTheSourceMovedByTheFinalTransformation) {
  const simulation::RangeSensor sensor;
  Cloud::Ptr source = scanCloud(room(), {0.3, 0.2, deg(5)}, sensor);
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(source);
  Cloud out;
  psm.align(out);
  ASSERT_TRUE(psm.hasConverged());
  ASSERT_EQ(out.size(), source->size());
  Cloud expected;
  pcl::transformPointCloud(*source, expected, psm.getFinalTransformation());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(expected[i].x)) {
      EXPECT_FALSE(std::isfinite(out[i].x));
      continue;
    }
    EXPECT_NEAR(out[i].x, expected[i].x, 1e-5);
    EXPECT_NEAR(out[i].y, expected[i].y, 1e-5);
  }
}

TEST(PsmRegistration, TargetPreprocessingIsCached) {
  const simulation::RangeSensor sensor;
  Cloud::Ptr target = scanCloud(room(), {0, 0, 0}, sensor);
  Psm psm;
  psm.setInputTarget(target);
  Cloud out;
  for (const Pose2& p : {Pose2{0.3, 0.2, deg(5)}, Pose2{-0.2, 0.1, deg(-3)}, Pose2{0.1, -0.3, deg(8)}}) {
    psm.setInputSource(scanCloud(room(), p, sensor));
    psm.align(out);
    ASSERT_TRUE(psm.hasConverged());
  }
  EXPECT_EQ(psm.getTargetPreprocessCount(), 1u);
  const Eigen::Matrix4f before = psm.getFinalTransformation();
  // Changing the cloud behind the same pointer does nothing until setInputTarget is called again.
  Cloud::Ptr other = scanCloud(room(), {0.2, 0, 0}, sensor);
  *target = *other;
  psm.align(out);
  EXPECT_TRUE(psm.getFinalTransformation().isApprox(before, 1e-5));
  psm.setInputTarget(target);
  psm.align(out);
  EXPECT_EQ(psm.getTargetPreprocessCount(), 2u);
  EXPECT_NEAR(psm.getFinalTransformation()(0, 3), 0.1 - 0.2, 0.005);
  psm.setMaxRange(8.0);  // a preprocessing parameter: the target is redone
  psm.align(out);
  EXPECT_EQ(psm.getTargetPreprocessCount(), 3u);
}

TEST(PsmRegistration, VisualizerIsCalledOncePerIteration) {
  const simulation::RangeSensor sensor;
  Psm psm;
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, sensor));
  int calls = 0;
  std::function<Psm::UpdateVisualizerCallbackSignature> callback =
      [&calls](const Cloud&, const pcl::Indices&, const Cloud&, const pcl::Indices&) { ++calls; };
  ASSERT_TRUE(psm.registerVisualizationCallback(callback));
  calls = 0;  // registering calls it once
  Cloud out;
  psm.align(out);
  ASSERT_TRUE(psm.hasConverged());
  EXPECT_GT(psm.getResult().iterations, 1);
  EXPECT_EQ(calls, psm.getResult().iterations);
}

TEST(PsmRegistration, BaseFitnessScoreSkipsNaNPoints) {
  const simulation::RangeSensor sensor;
  Psm::Ptr psm(new Psm);
  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr base = psm;
  base->setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  base->setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, sensor));
  Cloud out;
  const Eigen::Matrix4f guess = poseMatrix({0.2, 0.35, 0});
  psm->setMedianWindow(4);  // invalid: the final transformation stays at the guess
  base->align(out, guess);
  ASSERT_FALSE(base->hasConverged());
  const double unaligned = base->getFitnessScore();  // mean squared nearest-neighbour distance [m^2]
  psm->setMedianWindow(5);
  base->align(out, guess);
  ASSERT_TRUE(base->hasConverged());
  const double aligned = base->getFitnessScore();
  EXPECT_TRUE(std::isfinite(unaligned) && std::isfinite(aligned));
  EXPECT_LT(aligned, 0.25 * unaligned);
  EXPECT_LT(psm->getMeanResidual(), 0.005);
  EXPECT_GT(psm->getResult().used_bearings, 100u);
}

TEST(PsmRegistration, PresetFollowsTheTargetGridUnlessSet) {
  Psm psm;
  const simulation::RangeSensor utm = simulation::RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx);
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, utm));
  psm.setInputSource(scanCloud(room(), {0.1, 0, 0}, utm));
  Cloud out;
  psm.align(out);
  EXPECT_EQ(psm.getResolvedConfig().matching.orientation_window, 200);
  EXPECT_EQ(psm.getOrientationWindow(), 0);  // still "preset"
  psm.setSensorPreset(SensorModel::kHokuyoUrg04lx);
  psm.align(out);
  EXPECT_EQ(psm.getResolvedConfig().matching.orientation_window, 80);
  psm.setOrientationWindow(150);
  psm.align(out);
  EXPECT_EQ(psm.getResolvedConfig().matching.orientation_window, 150);
  EXPECT_EQ(psm.getResolvedConfig().matching.min_valid_points, 200u);
}

TEST(PsmRegistration, ExplicitScanGeometry) {
  const simulation::RangeSensor sensor;
  Psm psm;
  psm.setScanGeometry(sensor.geometry);
  psm.setInputTarget(scanCloud(room(), {0, 0, 0}, sensor));
  psm.setInputSource(scanCloud(room(), {0.3, 0.2, deg(5)}, sensor));
  Cloud out;
  psm.align(out);
  EXPECT_TRUE(psm.hasConverged());
  // A grid the cloud does not fit is bad input.
  psm.setTargetScanGeometry(ScanGeometry::centered(181, deg(90)));
  psm.align(out);
  EXPECT_EQ(psm.getFailureReason(), PsmFailure::kInvalidInput);
  EXPECT_NE(psm.getFailureMessage().find("target cloud"), std::string::npos) << psm.getFailureMessage();
}

template <typename PointT>
class PsmPointTypes : public ::testing::Test {};
using PointTypes = ::testing::Types<pcl::PointXYZ, pcl::PointXYZI, pcl::PointXYZRGB>;
TYPED_TEST_SUITE(PsmPointTypes, PointTypes);

TYPED_TEST(PsmPointTypes, AlignsEveryInstantiatedType) {
  const simulation::RangeSensor sensor;
  typename pcl::PointCloud<TypeParam>::Ptr target(new pcl::PointCloud<TypeParam>), source(new pcl::PointCloud<TypeParam>);
  fromPolarScan(simulation::castScan(room(), {0, 0, 0}, sensor), *target);
  fromPolarScan(simulation::castScan(room(), {0.3, 0.2, deg(5)}, sensor), *source);
  PolarScanMatching<TypeParam, TypeParam> psm;
  psm.setInputTarget(target);
  psm.setInputSource(source);
  pcl::PointCloud<TypeParam> out;
  psm.align(out);
  ASSERT_TRUE(psm.hasConverged()) << psm.getFailureMessage();
  EXPECT_NEAR(psm.getFinalTransformation()(0, 3), 0.3, 0.005);
}
