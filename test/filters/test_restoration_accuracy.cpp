// Restoration accuracy measured on the restored beams alone, behind a leg, where the hidden surface is
// not straight: a corner, a round pillar, an arc. The truth is the same scene ray-cast without the leg.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/common/angle.h>
#include <polarscan/filters/scan_points.h>
#include <polarscan/filters/scan_restoration.h>

#include "restoration_scenes.h"

namespace polarscan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** A hidden surface and the leg in front of it, seen from the origin looking along +x. */
struct HiddenSurface {
  const char* name;
  simulation::Scene statics;  ///< what stays
  Eigen::Vector2d leg;        ///< centre of the leg [m]
};

/** A concave right-angle corner at (3, 0), its walls running back towards the sensor at +-45 deg. */
HiddenSurface corner() {
  HiddenSurface s{"corner", {}, {1.0, 0.0}};
  s.statics.walls.push_back({{3.0, 0.0}, {0.5, 2.5}});
  s.statics.walls.push_back({{3.0, 0.0}, {0.5, -2.5}});
  return s;
}

/** A round pillar of radius 1.2 m at 4 m in front of a wall at 7 m. */
HiddenSurface pillar() {
  HiddenSurface s{"round pillar", {}, {1.0, 0.0}};
  s.statics.discs.push_back({{4.0, 0.0}, 1.2});
  s.statics.walls.push_back({{7.0, -8.0}, {7.0, 8.0}});
  return s;
}

/** A curved wall: the arc of radius 4 m around the sensor (a 1440-gon, sides of 1.7 cm). */
HiddenSurface arc() {
  HiddenSurface s{"arc", test::polygonScene(1440, 4.0), {1.0, 0.0}};
  return s;
}

/** What restoring one hidden surface gave on the beams the leg covered. */
struct Outcome {
  std::vector<std::size_t> leg_beams;  ///< beams whose ray hits the leg
  std::vector<std::size_t> restored;   ///< beams the filter restored
  std::vector<RestorationRun> runs;    ///< the filter's runs
  std::vector<double> error;           ///< per leg beam: restored range - true range [m]
  std::vector<double> chord_error;     ///< per leg beam: range on the anchors' chord - true range [m]
  std::vector<Eigen::Vector2d> restored_points;  ///< per leg beam
  Eigen::Vector2d left, right;         ///< the run's anchors, beams first-1 and last+1
  CurvatureSample g_left, g_right;     ///< the anchors' curvature values as restoreRun takes them

  double worst() const { return worstOf(error); }
  double worstChord() const { return worstOf(chord_error); }
  static double worstOf(const std::vector<double>& v) {
    double w = 0.0;
    for (double e : v) w = std::max(w, std::abs(e));
    return w;
  }
};

/** Range along `bearing` to the segment a-b, or NaN when the ray misses it. */
double rangeOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double bearing) {
  const Eigen::Vector2d u(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d e = b - a;
  const double det = -u.x() * e.y() + u.y() * e.x();
  const double r = (-a.x() * e.y() + a.y() * e.x()) / det;
  const double s = (u.x() * a.y() - u.y() * a.x()) / det;
  return (s >= -1e-9 && s <= 1 + 1e-9) ? r : std::nan("");
}

/** The scan of `h` on the LMS200 grid (181 beams over 180 deg), restored with `interpolation`. */
Outcome restoreHidden(const HiddenSurface& h, Interpolation interpolation) {
  simulation::Scene scene = h.statics;
  scene.discs.push_back({h.leg, test::kLegRadius});
  const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, simulation::RangeSensor{});
  Cloud::Ptr in(new Cloud);
  fromPolarScan(scan, *in);
  ScanRestoration<pcl::PointXYZ> f;
  f.setInterpolation(interpolation);
  f.setInputCloud(in);
  Cloud out;
  f.filter(out);
  const RestorationDiagnostics& d = f.getDiagnostics();

  Outcome o;
  o.runs = d.runs;
  simulation::Scene leg_only;
  leg_only.discs.push_back({h.leg, test::kLegRadius});
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (std::isfinite(simulation::castRay(leg_only, Eigen::Vector2d::Zero(), scan.geometry.bearing(i))))
      o.leg_beams.push_back(i);
    if (d.restored[i]) o.restored.push_back(i);
  }
  if (o.runs.size() != 1) return o;
  const RestorationRun& run = o.runs.front();
  ScanPoints points(in->size());
  for (std::size_t i = 0; i < in->size(); ++i) points[i] = Eigen::Vector2d((*in)[i].x, (*in)[i].y);
  o.left = points[run.first - 1];
  o.right = points[run.last + 1];
  o.g_left = backwardCurvature(points, d.segmentation, d.curvature, f.getLengthTolerance(), run.first - 1);
  o.g_right = forwardCurvature(d.segmentation, d.curvature, run.last + 1);
  for (std::size_t i : o.leg_beams) {
    const double b = scan.geometry.bearing(i);
    const double truth = simulation::castRay(h.statics, Eigen::Vector2d::Zero(), b);
    o.restored_points.emplace_back(out[i].x, out[i].y);
    o.error.push_back(o.restored_points.back().norm() - truth);
    o.chord_error.push_back(rangeOnSegment(o.left, o.right, b) - truth);
  }
  return o;
}

/** The run is the leg, restored with the interpolation asked for. */
void expectTheLegRestoredWith(const Outcome& o, Interpolation interpolation) {
  ASSERT_FALSE(o.leg_beams.empty());
  EXPECT_EQ(o.restored, o.leg_beams);
  ASSERT_EQ(o.runs.size(), 1u);
  EXPECT_EQ(o.runs[0].first, o.leg_beams.front());
  EXPECT_EQ(o.runs[0].last, o.leg_beams.back());
  EXPECT_EQ(o.runs[0].outcome, RunOutcome::kRestored);
  EXPECT_EQ(o.runs[0].restoration.used, interpolation) << toString(interpolation);
}

// Points are stored as float: a coordinate below 4 m to half an ulp, 2^-22 m = 2.4e-7 m; a restored point
// carries that of its own two coordinates and, through the chain, of its two anchors: 4 x 2.4e-7 ~ 1e-6 m.
constexpr double kFloatRounding = 1e-6;

TEST(RestorationAccuracy, CartesianPutsEveryRestoredBeamOnTheAnchorsChord) {
  // Eqs. (21)-(22) and the bearing resampling: the restored range is where the beam crosses the chord,
  // computed here independently of the filter.
  for (const HiddenSurface& h : {corner(), pillar(), arc()}) {
    const Outcome o = restoreHidden(h, Interpolation::kCartesian);
    expectTheLegRestoredWith(o, Interpolation::kCartesian);
    for (std::size_t k = 0; k < o.error.size(); ++k) EXPECT_NEAR(o.error[k], o.chord_error[k], kFloatRounding) << h.name;
  }
}

TEST(RestorationAccuracy, LinearAndPolynomialCurvatureFollowAnArcAroundTheSensor) {
  // On a circle about the sensor the tangent turns with the bearing, linearly in the beam index, and a
  // chord between two beams is parallel to the tangent at its middle: Eq. (15) between the anchors'
  // values at their chords' middles gives every step the direction of the arc's chord between its two
  // beams, so the chain's points lie on the circle. Left: the 1440-gon's distance from the circle,
  // R (1 - cos(pi / 1440)) = 9.5e-6 m, and float rounding. The chord cuts the arc by its sagitta,
  // R (1 - cos(8 deg / 2)) = 9.7 mm over the 8 gaps: the curvature interpolations must do better.
  const HiddenSurface h = arc();
  const double polygon = 4.0 * (1.0 - std::cos(M_PI / 1440));
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kPolynomial}) {
    const Outcome o = restoreHidden(h, i);
    expectTheLegRestoredWith(o, i);
    EXPECT_LE(o.worst(), polygon + kFloatRounding) << toString(i);
    EXPECT_GT(o.worstChord(), 100 * o.worst()) << toString(i);
  }
}

TEST(RestorationAccuracy, NearestCurvatureRestoresACornerHiddenInTheMiddleOfTheRun) {
  // The walls meet at bearing 0, halfway between the anchors (beams 86 and 94): Section 3.4.2 gives the
  // four steps nearer the left anchor wall 1's direction and the four nearer the right one wall 2's, and
  // the two straight legs, closed onto the right anchor, meet at the corner. Left: float rounding.
  const Outcome o = restoreHidden(corner(), Interpolation::kNearest);
  expectTheLegRestoredWith(o, Interpolation::kNearest);
  EXPECT_EQ(o.leg_beams.front() + o.leg_beams.back(), 2 * 90u);  // the scene is symmetric about beam 90
  EXPECT_LE(o.worst(), kFloatRounding);
  EXPECT_GT(o.worstChord(), 0.1);  // the chord cuts the corner by ~20 cm
}

TEST(RestorationAccuracy, LinearAndPolynomialCurvatureRoundACornerInsideItsTriangle) {
  // A chain whose direction turns one way from wall 1's to wall 2's, closed onto the right anchor, is
  // convex: it stays inside the triangle of the two anchors and the corner, never behind a wall and
  // never in front of the chord (float rounding allowed on both sides).
  const Eigen::Vector2d apex(3.0, 0.0);
  const auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
    const Eigen::Vector2d e = (b - a).normalized();
    return e.x() * (p - a).y() - e.y() * (p - a).x();
  };
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kPolynomial}) {
    const Outcome o = restoreHidden(corner(), i);
    expectTheLegRestoredWith(o, i);
    const double orientation = side(o.left, o.right, apex) > 0 ? 1.0 : -1.0;
    for (const Eigen::Vector2d& p : o.restored_points) {
      EXPECT_GE(orientation * side(o.left, o.right, p), -kFloatRounding) << toString(i);
      EXPECT_GE(orientation * side(o.right, apex, p), -kFloatRounding) << toString(i);
      EXPECT_GE(orientation * side(apex, o.left, p), -kFloatRounding) << toString(i);
    }
    EXPECT_LT(o.worst(), o.worstChord()) << toString(i);
  }
}

/** Tangent direction of the pillar where the beam at fractional index t meets it [rad]. */
double pillarTangent(const HiddenSurface& h, const ScanGeometry& grid, double t) {
  const simulation::Disc& pillar = h.statics.discs.front();
  const double b = grid.angle_min + t * grid.angle_increment;
  const Eigen::Vector2d u(std::cos(b), std::sin(b));
  const double along = u.dot(pillar.center);
  const double r = along - std::sqrt(pillar.radius * pillar.radius - (pillar.center - along * u).squaredNorm());
  const Eigen::Vector2d normal = r * u - pillar.center;
  return std::atan2(-normal.x(), normal.y());  // the normal turned by -90 deg: along increasing bearing
}

TEST(RestorationAccuracy, CurvatureInterpolationFollowsARoundPillarWithinTheErrorOfItsTangentLine) {
  // Off the sensor's centre the pillar's tangent phi(t) is no longer linear in the beam index t, and
  // Eq. (15) through the anchors' samples misses it: step k, at its middle t_k = is - 1/2 + k, is turned
  // by e_k = g^res(t_k) - phi(t_k) (phi from the analytic circle). The mean turn is a rotation of the
  // whole chain, which the closing similarity undoes; to first order the rest, e_k - mean e, moves the
  // chain's end by step * sum_k (e_k - mean e) = 0, so the closure moves nothing more, and point m is
  // off the surface by step * |sum_{k<m} (e_k - mean e)|. The second-order terms are below
  // d max|e_k - mean e|^2. The cubic of Eq. (19) meets the same two samples and two more of the same
  // smooth phi; it is held to the bound of the line.
  const HiddenSurface h = pillar();
  const ScanGeometry grid = simulation::RangeSensor{}.geometry;
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kPolynomial}) {
    const Outcome o = restoreHidden(h, i);
    expectTheLegRestoredWith(o, i);
    const std::size_t left = o.runs[0].first - 1;
    const std::size_t steps = o.runs[0].last - o.runs[0].first + 2;
    std::vector<double> turn(steps);
    double mean = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
      const double t = static_cast<double>(left + k) + 0.5;
      turn[k] = wrapAngle(linearCurvature(o.g_left, o.g_right, t) - pillarTangent(h, grid, t));
      mean += turn[k] / static_cast<double>(steps);
    }
    const double d = (o.right - o.left).norm();
    const double step = d / static_cast<double>(steps);
    double delta = 0.0, partial = 0.0, drift = 0.0;
    for (double e : turn) {
      delta = std::max(delta, std::abs(e - mean));
      partial += e - mean;
      drift = std::max(drift, std::abs(partial));
    }
    const double bound = step * drift + d * delta * delta;
    std::cout << "[ pillar ] " << toString(i) << ": worst " << o.worst() * 1000 << " mm, bound " << bound * 1000
              << " mm, chord " << o.worstChord() * 1000 << " mm\n";
    EXPECT_LE(o.worst(), bound + kFloatRounding) << toString(i);
    EXPECT_LT(bound, o.worstChord()) << "the bound must say more than the chord does";
  }
}

TEST(RestorationAccuracy, BackwardCurvatureHoldsTheWallsDirectionAtANoisySegmentEnd) {
  // A wall at 4 m with 5 mm range noise, cut by a leg at 1 m: the left anchor ends its segment. Eq. (11)
  // there spans one gap (g_N = g_{N-1}), 7 cm, and tilts by atan(sqrt(2) sigma / 7 cm) ~ 6 deg per
  // standard deviation. backwardCurvature() spans the straight chain w..i arriving at the anchor: its two
  // ends' noise across the wall (radial noise times cos(bearing) <= sigma, independent) tilts it by at most
  // 4 sqrt(2) sigma / |p_i - p_w| at 4 standard deviations (1 in 16000 per scan; 50 seeds are drawn).
  // The chain stops once its path exceeds its chord by U = 1 cm; each 7 cm step adds about
  // (sqrt(2) sigma)^2 / (2 * 7 cm) = 0.36 mm of excess, so it is expected to run ~28 steps; 6 or fewer
  // would need about 5 times the expected excess (chi-square with 6 degrees of freedom beyond 28:
  // p ~ 1e-4).
  const double sigma = 0.005;
  simulation::Scene scene = test::wallScene(4.0);
  scene.discs.push_back({{1.0, 0.0}, test::kLegRadius});
  simulation::RangeSensor sensor;
  sensor.noise_sigma = sigma;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    const PolarScan scan = simulation::castScan(scene, simulation::Pose2{}, sensor, &rng);
    ScanPoints points;
    toScanPoints(scan, points);
    ScanSegmentation segmentation;
    segmentScan(scan, points, SegmentationParameters{}, segmentation);
    CurvatureFunction curvature;
    computeCurvatureFunction(points, segmentation, 0.01, curvature);
    // The left anchor: the last wall beam before the leg (the wall is at x = 4, the leg nearer).
    std::size_t anchor = 0;
    while (!(points[anchor + 1].x() < 3.0)) ++anchor;
    ASSERT_EQ(segmentation.segments[static_cast<std::size_t>(segmentation.segment_index[anchor])].last, anchor);
    const CurvatureSample backward = backwardCurvature(points, segmentation, curvature, 0.01, anchor);
    const double chain = 2.0 * (static_cast<double>(anchor) - backward.position);  // beams w..i
    ASSERT_GT(chain, 6.0) << "seed " << seed;
    const double length = (points[anchor] - points[anchor - static_cast<std::size_t>(chain)]).norm();
    EXPECT_LE(std::abs(wrapAngle(backward.value - M_PI / 2)), 4.0 * std::sqrt(2.0) * sigma / length) << "seed " << seed;
  }
}

}  // namespace
}  // namespace polarscan
