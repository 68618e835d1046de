// ScanRestoration<PointT> on ray-cast scans with known static surfaces, its layout and its edge cases.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <random>

#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/impl/scan_restoration.hpp>  // for PointXYZL, which the library does not instantiate
#include <polarscan/filters/target_size_bounds.h>

#include "restoration_scenes.h"

namespace polarscan {
namespace {

using test::kDeg;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const Interpolation kAllInterpolations[] = {Interpolation::kLinear, Interpolation::kNearest,
                                            Interpolation::kPolynomial, Interpolation::kCartesian};

Cloud::Ptr cloudOf(const PolarScan& scan) {
  Cloud::Ptr cloud(new Cloud);
  fromPolarScan(scan, *cloud);
  return cloud;
}

Cloud restore(ScanRestoration<pcl::PointXYZ>& filter, const PolarScan& scan) {
  filter.setInputCloud(cloudOf(scan));
  Cloud out;
  filter.filter(out);
  return out;
}

bool finite(const pcl::PointXYZ& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/** The output holds exactly the points fromPolarScan makes of `scan`. */
void expectUnchanged(const Cloud& out, const PolarScan& scan) {
  const Cloud::Ptr in = cloudOf(scan);
  ASSERT_EQ(out.size(), in->size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(finite(out[k]), finite((*in)[k])) << k;
    if (finite(out[k])) {
      EXPECT_EQ(out[k].x, (*in)[k].x) << k;
      EXPECT_EQ(out[k].y, (*in)[k].y) << k;
    }
  }
}

/** Float rounding left on a restored point of a noise-free scene. A coordinate below 8 m is stored to
  * half an ulp, 2^-21 m = 4.8e-7 m; a restored point carries that of its own two coordinates and, through
  * the chain, of its two anchors: 4 x 4.8e-7 m ~ 2e-6 m. */
constexpr double kFloatRounding = 2e-6;

/** Largest |x - wall_x| over the finite points of a cloud [m]. */
double maxWallDistance(const Cloud& cloud, double wall_x) {
  double worst = 0.0;
  for (const auto& p : cloud) if (finite(p)) worst = std::max(worst, std::abs(p.x - wall_x));
  return worst;
}

/** Beams whose ray hits a disc of the scene before anything else. */
std::vector<std::size_t> legBeams(const simulation::Scene& scene, const PolarScan& scan) {
  simulation::Scene legs;
  legs.discs = scene.discs;
  std::vector<std::size_t> beams;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = simulation::castRay(legs, Eigen::Vector2d::Zero(), scan.geometry.bearing(i));
    if (std::isfinite(r) && std::abs(r - scan.ranges[i]) < 1e-4) beams.push_back(i);
  }
  return beams;
}

// --- a wall occluded by people's legs ----------------------------------------------------------------

struct LegCase {
  const char* name;
  SensorModel sensor;
  std::vector<double> distances;  // one person per distance [m]
  double noise;                   // range noise sigma [m]
};

/** The filter for a leg case: the published bounds at 181 beams; Appendix A for 0.13 m legs up to 3 m
  * otherwise (the published c1 = 0.035 keeps 181-beam legs beyond ~1.2 m: they cover < 7 beams). */
ScanRestoration<pcl::PointXYZ> legFilter(const LegCase& c, Interpolation interpolation) {
  ScanRestoration<pcl::PointXYZ> f;
  f.setInterpolation(interpolation);
  if (c.sensor != SensorModel::kSickLms200_181) {
    const SensorSpec spec = sensorSpec(c.sensor);
    ObstacleScenario scenario;
    scenario.obstacle_diameter = 2.0 * test::kLegRadius;
    scenario.beam_count = spec.geometry.beam_count;
    scenario.resolution = spec.geometry.angle_increment;
    const TargetSizeBounds b = computeTargetSizeBounds(scenario);
    f.setTargetSizeBounds(b.c1, b.c2);
  }
  return f;
}

/** How far the restored leg beams are from the hidden wall, and how far they may be. */
struct LegRestoration {
  double worst = 0.0;  ///< largest |x - 4 m| over the restored leg beams [m]
  double bound = 0.0;  ///< the largest derived limit of the runs (see restoreLegs) [m]
};

/** Restores the leg case; checks every leg beam was restored and nothing else. The limit of a run with
  * anchors L, R (d apart, at a_L, a_R from the wall x = 4):
  * - Cartesian: the chord of Eqs. (21)-(22) lies between the anchors, within max(a_L, a_R) of the wall.
  * - Linear and nearest: every step of the chain points between g_L and g_R, within delta of the wall's
  *   direction; the chord between the anchors within c = atan(|a_R - a_L| / d). The closing similarity
  *   turns the chain by at most delta + c, so every step is within D = 2 delta + 2 c of the chord, and a
  *   path from L to R whose steps stay within D of its chord strays from it by at most d/2 tan D.
  *   Limit: max(a_L, a_R) + d/2 tan D.
  * - Polynomial: no limit from its samples. The cubic of Eq. (19) takes its slope from g_{is-2} and
  *   g_{is-1}, two backward chains that end one beam apart, and extrapolates their difference, which is
  *   noise, over the run; its steps need not stay between its samples (measured with 5 mm noise at 1081
  *   beams: 2.0 cm off, against a limit of 1.4 cm from its four samples). Without noise it is held to
  *   float rounding like the others.
  * Without noise every anchor lies on the wall and every g is the wall's direction: only float rounding
  * is left (kFloatRounding). */
LegRestoration restoreLegs(const LegCase& c, Interpolation interpolation) {
  simulation::Scene scene = test::wallScene(4.0);
  const double bearings[] = {-25 * kDeg, 5 * kDeg, 30 * kDeg};
  for (std::size_t k = 0; k < c.distances.size(); ++k) test::addPerson(scene, c.distances[k], bearings[k]);
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(c.sensor, c.noise);
  std::mt19937 rng(7);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, sensor, &rng);
  ScanRestoration<pcl::PointXYZ> f = legFilter(c, interpolation);
  const Cloud::Ptr in = cloudOf(scan);
  f.setInputCloud(in);
  Cloud out;
  f.filter(out);
  const RestorationDiagnostics& d = f.getDiagnostics();
  EXPECT_EQ(out.size(), scan.ranges.size());
  const std::vector<std::size_t> legs = legBeams(scene, scan);
  EXPECT_GT(legs.size(), 0u);
  for (std::size_t i : legs) EXPECT_TRUE(d.restored[i]) << c.name << ": leg beam " << i << " kept";
  // Nothing but the people: a restored beam lies between the outer leg beams of one person (the wall
  // seen between a person's legs is a small segment too, a target by Eq. (13)).
  std::vector<std::uint8_t> within_person(scan.ranges.size(), 0);
  const simulation::RangeSensor clean = simulation::RangeSensor::fromModel(c.sensor);
  for (std::size_t k = 0; k < c.distances.size(); ++k) {
    simulation::Scene person;
    test::addPerson(person, c.distances[k], bearings[k]);
    const std::vector<std::size_t> beams = legBeams(person, simulation::castScan(person, simulation::Pose2{}, clean));
    if (!beams.empty()) std::fill(within_person.begin() + beams.front(), within_person.begin() + beams.back() + 1, 1);
  }
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (d.restored[i]) {
      EXPECT_TRUE(within_person[i]) << c.name << ": beam " << i << " restored, no person there";
    }
  }

  ScanPoints points(in->size());
  for (std::size_t i = 0; i < in->size(); ++i) points[i] = Eigen::Vector2d((*in)[i].x, (*in)[i].y);
  const double wall_direction = M_PI / 2;  // the wall x = 4 runs along +y, the way the bearings turn
  LegRestoration r;
  for (const RestorationRun& run : d.runs) {
    if (run.outcome != RunOutcome::kRestored) continue;
    const Eigen::Vector2d left = points[run.first - 1], right = points[run.last + 1];
    const double a = std::max(std::abs(left.x() - 4.0), std::abs(right.x() - 4.0));
    double bound = a;
    if (run.restoration.used == Interpolation::kPolynomial) {
      bound = c.noise > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;  // see above
    } else if (run.restoration.used != Interpolation::kCartesian) {
      const CurvatureSample samples[2] = {
          backwardCurvature(points, d.segmentation, d.curvature, f.getLengthTolerance(), run.first - 1),
          forwardCurvature(d.segmentation, d.curvature, run.last + 1)};
      double delta = 0.0;
      for (const CurvatureSample& g : samples) delta = std::max(delta, std::abs(wrapAngle(g.value - wall_direction)));
      const double span = (right - left).norm();
      const double chord_tilt = std::atan(std::abs(right.x() - left.x()) / span);
      bound += 0.5 * span * std::tan(2.0 * delta + 2.0 * chord_tilt);
    }
    r.bound = std::max(r.bound, bound + kFloatRounding);
    for (std::size_t i = run.first; i <= run.last; ++i) r.worst = std::max(r.worst, std::abs(out[i].x - 4.0));
  }
  return r;
}

const LegCase kLegCases[] = {
    {"lms200-181, person at 1 m", SensorModel::kSickLms200_181, {1.0}, 0.0},
    {"utm30lx-1081, people at 1, 2, 3 m", SensorModel::kHokuyoUtm30lx, {1.0, 2.0, 3.0}, 0.0},
    {"utm30lx-1081, people at 1, 2, 3 m, noise 5 mm", SensorModel::kHokuyoUtm30lx, {1.0, 2.0, 3.0}, 0.005},
};

TEST(ScanRestorationLegs, EveryInterpolationPutsTheHiddenWallBackOnTheLegBeams) {
  for (const LegCase& c : kLegCases)
    for (Interpolation i : kAllInterpolations) {
      const LegRestoration r = restoreLegs(c, i);
      std::cout << "[ legs ] " << c.name << ", " << toString(i) << ": worst " << r.worst * 100 << " cm, limit "
                << r.bound * 100 << " cm\n";
      EXPECT_LE(r.worst, r.bound) << c.name << ", " << toString(i);
      if (c.noise == 0.0) {
        EXPECT_LE(r.bound, 4e-6) << c.name << ", " << toString(i);  // rounding alone
      }
    }
}

TEST(ScanRestorationLegs, TouchingLegsAreAdjacentTargetsRestoredAsOneRun) {
  simulation::Scene scene = test::wallScene(4.0);
  scene.discs.push_back({{1.0, 0.0}, test::kLegRadius});
  scene.discs.push_back({{1.2, 0.13}, test::kLegRadius});  // behind and beside: a jump, no wall between
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  ScanRestoration<pcl::PointXYZ> f;
  f.setTargetSizeBounds(2.0 / 181.0, 0.062);
  const Cloud out = restore(f, scan);
  const RestorationDiagnostics& d = f.getDiagnostics();
  ASSERT_EQ(d.targets.size(), 2u);
  EXPECT_EQ(d.targets[0].last + 1, d.targets[1].first);
  ASSERT_EQ(d.runs.size(), 1u);
  EXPECT_EQ(d.runs[0].first, d.targets[0].first);
  EXPECT_EQ(d.runs[0].last, d.targets[1].last);
  EXPECT_EQ(d.runs[0].outcome, RunOutcome::kRestored);
  EXPECT_LE(maxWallDistance(out, 4.0), kFloatRounding);  // noise-free: both anchors and g on the wall
}

// --- a door opened in a wall -------------------------------------------------------------------------

TEST(ScanRestorationDoor, GradientRuleFindsTheOpenedDoor) {
  const test::DoorScene door;
  const simulation::Scene scene = door.scene();
  const PolarScan scan = simulation::castScan(scene, door.pose(), simulation::RangeSensor{});
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kCartesian}) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    const RestorationDiagnostics& d = f.getDiagnostics();
    ASSERT_EQ(d.targets.size(), 1u);
    EXPECT_EQ(d.targets[0].reason, TargetReason::kCurvatureGradient);
    // Every beam on the door leaf is in the target; the door shares one segment with the wall.
    simulation::Scene leaf_only;
    leaf_only.walls.push_back(door.doorLeaf());
    std::size_t leaf_beams = 0;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      const double r = simulation::castRay(leaf_only, {door.sensor_x, 0.0}, M_PI / 2 + scan.geometry.bearing(b));
      if (!std::isfinite(r) || std::abs(r - scan.ranges[b]) > 1e-4 || r > door.wall_y - 0.01) continue;
      ++leaf_beams;
      EXPECT_GE(b, d.targets[0].first);
      EXPECT_LE(b, d.targets[0].last);
    }
    EXPECT_GE(leaf_beams, 5u);
    EXPECT_EQ(d.segmentation.segment_index[d.targets[0].first], d.segmentation.segment_index[d.targets[0].last]);
    // The restored scan shows the closed wall (sensor x is the distance towards the wall); noise-free,
    // both anchors and their curvature values lie on the wall.
    EXPECT_LE(maxWallDistance(out, door.wall_y), kFloatRounding) << toString(i);
  }
}

// --- scans that must come back unchanged -------------------------------------------------------------

TEST(ScanRestorationStatic, ScanWithoutSmallSegmentsOrSharpTurnsIsReturnedUnchanged) {
  const PolarScan scan =
      simulation::castScan(test::polygonScene(16, 3.0), simulation::Pose2{}, simulation::RangeSensor{});
  for (Interpolation i : kAllInterpolations) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    EXPECT_TRUE(f.getDiagnostics().targets.empty());
    expectUnchanged(out, scan);
  }
}

TEST(ScanRestorationStatic, RoomSeenCornerToCornerIsReturnedUnchanged) {
  // Two 90 deg turns inside one segment with the 53-beam back wall between them: wider than c2 N, so
  // the gradient rule does not take the wall for a door.
  const PolarScan scan = simulation::castScan(test::roomScene(), simulation::Pose2{}, simulation::RangeSensor{});
  for (Interpolation i : kAllInterpolations) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    const RestorationDiagnostics& d = f.getDiagnostics();
    ASSERT_EQ(d.segmentation.segments.size(), 1u) << "the corners must not break the segment";
    EXPECT_TRUE(d.targets.empty()) << toString(i);
    expectUnchanged(out, scan);
  }
}

TEST(ScanRestorationStatic, RecessBehindTheWallIsNotOccludingAndStaysUnchanged) {
  // The recess's mouth is two sharp turns 8 beams apart (within c2 N): a gradient target, but the
  // chord across the mouth passes 0.3 m in front of the measured recess, which therefore hides nothing.
  const PolarScan scan = simulation::castScan(test::recessScene(), simulation::Pose2{}, simulation::RangeSensor{});
  for (Interpolation i : kAllInterpolations) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    const RestorationDiagnostics& d = f.getDiagnostics();
    ASSERT_EQ(d.targets.size(), 1u) << toString(i);
    EXPECT_EQ(d.targets[0].reason, TargetReason::kCurvatureGradient);
    ASSERT_EQ(d.runs.size(), 1u);
    EXPECT_EQ(d.runs[0].outcome, RunOutcome::kNotOccluding) << toString(i);
    for (std::size_t k = 0; k < out.size(); ++k) EXPECT_FALSE(d.restored[k]) << k;
    expectUnchanged(out, scan);
  }
}

TEST(ScanRestorationStatic, AdjacentTargetsFailingTogetherAreTriedOneByOne) {
  // Wall at 3 m; beams 60..69 see a far wall at 7 m through a gap (a 10-point size target), beams
  // 70..77 a leg at 1 m. Together their chord 59 -> 78 passes in front of the far wall: split, the far
  // piece stays (its chord 59 -> 70 is in front of it too), the leg is restored behind itself.
  PolarScan scan;
  scan.geometry = ScanGeometry::centered(181, M_PI);
  scan.ranges.assign(181, 3.0f);
  for (std::size_t i = 60; i <= 69; ++i) scan.ranges[i] = 7.0f;
  for (std::size_t i = 70; i <= 77; ++i) scan.ranges[i] = 1.0f;
  ScanRestoration<pcl::PointXYZ> f;
  const Cloud out = restore(f, scan);
  const RestorationDiagnostics& d = f.getDiagnostics();
  ASSERT_EQ(d.targets.size(), 2u);
  ASSERT_EQ(d.runs.size(), 2u);
  EXPECT_EQ(d.runs[0].first, 60u);
  EXPECT_EQ(d.runs[0].outcome, RunOutcome::kNotOccluding);
  EXPECT_EQ(d.runs[1].first, 70u);
  EXPECT_EQ(d.runs[1].outcome, RunOutcome::kRestored);
  const Cloud::Ptr in = cloudOf(scan);
  for (std::size_t k = 60; k <= 69; ++k) {
    EXPECT_FALSE(d.restored[k]) << k;
    EXPECT_EQ(out[k].x, (*in)[k].x) << k;
  }
  for (std::size_t k = 70; k <= 77; ++k) {
    EXPECT_TRUE(d.restored[k]) << k;
    EXPECT_GT(std::hypot(out[k].x, out[k].y), 2.9) << k;
  }
}

TEST(ScanRestorationEdges, NaNOnlyInputIsPassedThrough) {
  Cloud::Ptr in(new Cloud);
  in->resize(181);
  for (auto& p : *in) p.x = p.y = p.z = kNaN;
  ScanRestoration<pcl::PointXYZ> f;
  f.setInputCloud(in);
  Cloud out;
  f.filter(out);
  ASSERT_EQ(out.size(), 181u);
  for (const auto& p : out) EXPECT_FALSE(finite(p));
  EXPECT_FALSE(f.getDiagnostics().note.empty());
  f.setScanGeometry(ScanGeometry::centered(181, M_PI));  // the same with a known grid
  f.filter(out);
  ASSERT_EQ(out.size(), 181u);
  for (const auto& p : out) EXPECT_FALSE(finite(p));
}

TEST(ScanRestorationEdges, FewerThanFivePoints) {
  for (std::size_t n : {2u, 3u, 4u}) {
    PolarScan scan;
    scan.geometry = ScanGeometry::centered(n, 3 * kDeg);  // increment below lambda
    scan.ranges.assign(n, 1.0f);
    ScanRestoration<pcl::PointXYZ> f;
    f.setScanGeometry(scan.geometry);
    f.setTargetSizeBounds(0.0, 1.0);  // every segment is a target: still nothing to anchor on
    expectUnchanged(restore(f, scan), scan);
  }
}

TEST(ScanRestorationEdges, TargetsTouchingTheFirstOrLastBeamOrNoReturnsStayUnchanged) {
  // A leg at 1 m fills beams 0..7; another ends at the last beam; a third borders beams without return.
  PolarScan scan;
  scan.geometry = ScanGeometry::centered(181, M_PI);
  scan.ranges.assign(181, 3.0f);
  for (std::size_t i = 0; i <= 7; ++i) scan.ranges[i] = 1.0f;
  for (std::size_t i = 172; i <= 180; ++i) scan.ranges[i] = 1.0f;
  for (std::size_t i = 90; i <= 97; ++i) scan.ranges[i] = 1.0f;
  scan.ranges[89] = kNaN;
  for (std::size_t i = 120; i <= 127; ++i) scan.ranges[i] = 1.0f;
  scan.ranges[128] = kNaN;
  ScanRestoration<pcl::PointXYZ> f;
  const Cloud out = restore(f, scan);
  const RestorationDiagnostics& d = f.getDiagnostics();
  ASSERT_EQ(d.runs.size(), 4u);
  EXPECT_EQ(d.runs[0].outcome, RunOutcome::kNoLeftNeighbour);
  EXPECT_EQ(d.runs[1].outcome, RunOutcome::kNoLeftNeighbour);
  EXPECT_EQ(d.runs[2].outcome, RunOutcome::kNoRightNeighbour);
  EXPECT_EQ(d.runs[3].outcome, RunOutcome::kNoRightNeighbour);
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_FALSE(d.restored[k]);
  expectUnchanged(out, scan);
}

TEST(ScanRestorationEdges, AllTargetsScanIsUnchanged) {
  PolarScan scan;
  scan.geometry = ScanGeometry::centered(181, M_PI);
  scan.ranges.assign(181, kNaN);
  for (std::size_t i = 60; i <= 67; ++i) scan.ranges[i] = 1.0f;  // the only returns: one leg
  ScanRestoration<pcl::PointXYZ> f;
  const Cloud out = restore(f, scan);
  ASSERT_EQ(f.getDiagnostics().targets.size(), 1u);
  expectUnchanged(out, scan);
}

TEST(ScanRestorationEdges, CurvatureMethodsFallBackToCartesianBesideAOnePointSegment) {
  // Wall at 3 m, a leg on beams 100..107, beam 98 without return: the left anchor 99 is a one-point
  // segment without curvature value.
  PolarScan scan;
  scan.geometry = ScanGeometry::centered(181, M_PI);
  scan.ranges.assign(181, 3.0f);
  for (std::size_t i = 100; i <= 107; ++i) scan.ranges[i] = 1.0f;
  scan.ranges[98] = kNaN;
  for (Interpolation i : kAllInterpolations) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    const RestorationDiagnostics& d = f.getDiagnostics();
    ASSERT_EQ(d.runs.size(), 1u);
    EXPECT_EQ(d.runs[0].outcome, RunOutcome::kRestored);
    EXPECT_EQ(d.runs[0].restoration.used, Interpolation::kCartesian);
    for (std::size_t k = 100; k <= 107; ++k) EXPECT_NEAR(std::hypot(out[k].x, out[k].y), 3.0, 0.01);
  }
}

TEST(ScanRestorationEdges, RandomScansNeverInventOrLoseReturns) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> range(0.3f, 6.0f);
  std::uniform_int_distribution<int> coin(0, 9);
  for (int trial = 0; trial < 200; ++trial) {
    PolarScan scan;
    scan.geometry = ScanGeometry::centered(181, M_PI);
    scan.ranges.resize(181);
    float r = range(rng);
    for (auto& v : scan.ranges) {
      const int c = coin(rng);
      if (c == 0) r = range(rng);               // a jump
      v = c == 1 ? kNaN : r + 0.01f * (c - 5);  // steps and holes
    }
    for (Interpolation i : kAllInterpolations) {
      ScanRestoration<pcl::PointXYZ> f;
      f.setInterpolation(i);
      f.setScanGeometry(scan.geometry);
      f.setTargetSizeBounds(0.01, 0.2);
      const Cloud out = restore(f, scan);
      ASSERT_EQ(out.size(), 181u);
      for (std::size_t k = 0; k < 181; ++k) ASSERT_EQ(finite(out[k]), std::isfinite(scan.ranges[k])) << k;
    }
  }
}

// --- layout, fields, resampling, PCL interface ----------------------------------------------------------

TEST(ScanRestorationLayout, RestoredBeamsLieOnTheirOwnBearingsAndFeedBackIntoTheScanModel) {
  simulation::Scene scene = test::wallScene(4.0);
  test::addPerson(scene, 1.0, 5 * kDeg);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  for (Interpolation i : kAllInterpolations) {
    ScanRestoration<pcl::PointXYZ> f;
    f.setInterpolation(i);
    const Cloud out = restore(f, scan);
    std::size_t restored = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (!f.getDiagnostics().restored[k]) continue;
      ++restored;
      EXPECT_NEAR(std::atan2(out[k].y, out[k].x), scan.geometry.bearing(k), 1e-5);
    }
    EXPECT_GT(restored, 0u);
    EXPECT_NO_THROW(toPolarScan(out, scan.geometry));
  }
}

TEST(ScanRestorationLayout, WithoutResamplingCartesianPointsAreEquallySpacedOnTheChord) {
  simulation::Scene scene = test::wallScene(4.0);
  test::addPerson(scene, 1.0, 5 * kDeg);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  ScanRestoration<pcl::PointXYZ> f;
  f.setInterpolation(Interpolation::kCartesian);
  f.setResampleToBearingGrid(false);
  const Cloud out = restore(f, scan);
  const Cloud::Ptr in = cloudOf(scan);
  ASSERT_FALSE(f.getDiagnostics().runs.empty());
  for (const RestorationRun& run : f.getDiagnostics().runs) {
    const Eigen::Vector2d left((*in)[run.first - 1].x, (*in)[run.first - 1].y);
    const Eigen::Vector2d right((*in)[run.last + 1].x, (*in)[run.last + 1].y);
    for (std::size_t j = run.first; j <= run.last; ++j) {
      const Eigen::Vector2d expected = cartesianLinear(left, right, j, run.first, run.last);
      EXPECT_NEAR(out[j].x, expected.x(), 1e-5);
      EXPECT_NEAR(out[j].y, expected.y(), 1e-5);
    }
  }
}

TEST(ScanRestorationLayout, OtherFieldsAreKeptAndDroppedBeamsComeBackAsNaN) {
  simulation::Scene scene = test::wallScene(4.0);
  test::addPerson(scene, 1.0, 5 * kDeg);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  pcl::PointCloud<pcl::PointXYZI>::Ptr in(new pcl::PointCloud<pcl::PointXYZI>);
  fromPolarScan(scan, *in);
  for (std::size_t k = 0; k < in->size(); ++k) (*in)[k].intensity = static_cast<float>(k);
  pcl::PointCloud<pcl::PointXYZI>::Ptr dropped(new pcl::PointCloud<pcl::PointXYZI>);
  for (const auto& p : *in) if (std::isfinite(p.x)) dropped->push_back(p);  // as laser_geometry does
  ScanRestoration<pcl::PointXYZI> f;
  f.setScanGeometry(scan.geometry);
  f.setInputCloud(dropped);
  pcl::PointCloud<pcl::PointXYZI> out;
  f.filter(out);
  ASSERT_EQ(out.size(), 181u);
  EXPECT_EQ(out.width, 181u);
  EXPECT_EQ(out.height, 1u);
  EXPECT_FALSE(out.is_dense);
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(std::isfinite(out[k].x), std::isfinite(scan.ranges[k]));
    if (std::isfinite(out[k].x)) {
      EXPECT_EQ(out[k].intensity, static_cast<float>(k));
    }
  }
}

TEST(ScanRestorationInterface, OtherPointTypesThroughTheImplHeader) {
  simulation::Scene scene = test::wallScene(4.0);
  test::addPerson(scene, 1.0, 5 * kDeg);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  pcl::PointCloud<pcl::PointXYZL>::Ptr in(new pcl::PointCloud<pcl::PointXYZL>);
  fromPolarScan(scan, *in);
  for (auto& p : *in) p.label = 7;
  ScanRestoration<pcl::PointXYZL> f;
  f.setInputCloud(in);
  pcl::PointCloud<pcl::PointXYZL> out;
  f.filter(out);
  ASSERT_EQ(out.size(), in->size());
  EXPECT_FALSE(f.getDiagnostics().runs.empty());
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!std::isfinite(out[k].x)) continue;
    EXPECT_EQ(out[k].label, 7u);
    EXPECT_NEAR(out[k].x, 4.0, 0.03);
  }
}

TEST(ScanRestorationInterface, DefaultsAreThePapers) {
  ScanRestoration<pcl::PointXYZRGB> f;
  EXPECT_EQ(f.getInterpolation(), Interpolation::kLinear);
  EXPECT_EQ(f.getSegmentation(), SegmentationMethod::kAdaptiveBreakpoint);
  EXPECT_DOUBLE_EQ(f.getBreakpointAngle(), 10 * kDeg);
  EXPECT_DOUBLE_EQ(f.getRangeNoise(), 0.01);
  EXPECT_DOUBLE_EQ(f.getBreakpointDistance(), 0.1);
  EXPECT_DOUBLE_EQ(f.getMinTargetFraction(), 0.035);
  EXPECT_DOUBLE_EQ(f.getMaxTargetFraction(), 0.062);
  EXPECT_DOUBLE_EQ(f.getGradientThreshold(), 30 * kDeg);
  EXPECT_DOUBLE_EQ(f.getLengthTolerance(), 0.01);
  EXPECT_DOUBLE_EQ(f.getMaxChainClosure(), 0.5);
  EXPECT_TRUE(f.getResampleToBearingGrid());
}

TEST(ScanRestorationInterface, ParametersOutOfRangeAreReported) {
  simulation::Scene scene = test::wallScene(4.0);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  ScanRestoration<pcl::PointXYZ> f;
  f.setGradientThreshold(0.0);
  // As PCL's filters: no exception out of filter(), an empty output and the reason.
  Cloud out;
  EXPECT_NO_THROW(out = restore(f, scan));
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(out.width * out.height, 0u);
  EXPECT_NE(f.getFailureMessage().find("gradient threshold"), std::string::npos) << f.getFailureMessage();
  f.setGradientThreshold(30 * kDeg);
  f.setTargetSizeBounds(0.1, 0.05);
  EXPECT_TRUE(restore(f, scan).empty());
  EXPECT_NE(f.getFailureMessage().find("c1"), std::string::npos) << f.getFailureMessage();
  f.setTargetSizeBounds(0.035, 0.062);
  EXPECT_EQ(restore(f, scan).size(), scan.ranges.size());
  EXPECT_TRUE(f.getFailureMessage().empty()) << "a successful filter() clears the reason";
  ScanGeometry bad;
  EXPECT_THROW(f.setScanGeometry(bad), ScanModelError);
}

TEST(ScanRestorationInterface, CloudOffTheScanModelGivesEmptyOutputAndReason) {
  // Bearings that go back and forth fit no scan grid: PCL_ERROR, an empty output, no exception.
  Cloud::Ptr cloud(new Cloud);
  for (int k = 0; k < 40; ++k) {
    const double b = (k % 2 == 0 ? 1.0 : -1.0) * (0.01 * k);
    cloud->push_back(pcl::PointXYZ(static_cast<float>(3.0 * std::cos(b)), static_cast<float>(3.0 * std::sin(b)), 0.f));
  }
  ScanRestoration<pcl::PointXYZ> f;
  pcl::Filter<pcl::PointXYZ>& filter = f;
  filter.setInputCloud(cloud);
  Cloud out;
  out.push_back(pcl::PointXYZ(1.f, 2.f, 3.f));  // whatever the output held is replaced
  EXPECT_NO_THROW(filter.filter(out));
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(f.getFailureMessage().empty());
}

TEST(ScanRestorationInterface, WorksThroughAPclFilterPointer) {
  simulation::Scene scene = test::wallScene(4.0);
  test::addPerson(scene, 1.0, 5 * kDeg);
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  auto restoration = std::make_shared<ScanRestoration<pcl::PointXYZ>>();
  restoration->setInterpolation(parseInterpolation("cartesian"));
  pcl::Filter<pcl::PointXYZ>::Ptr filter = restoration;
  filter->setInputCloud(cloudOf(scan));
  Cloud::Ptr out(new Cloud);
  filter->filter(*out);
  EXPECT_EQ(out->size(), 181u);
  EXPECT_LE(maxWallDistance(*out, 4.0), kFloatRounding);  // noise-free: the chord lies on the wall
  EXPECT_FALSE(restoration->getDiagnostics().runs.empty());
}

}  // namespace
}  // namespace polarscan
