// The cross-scan detector on hand-made scenes: which beams are targets (issue 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <polarscan/filters/scan_restorer.h>
#include <polarscan/robust/moved_returns.h>
#include <polarscan/simulation/ray_caster.h>

#include "robust_scenes.h"

namespace polarscan {
namespace {

using simulation::Pose2;
using simulation::RangeSensor;
using simulation::Scene;

RangeSensor sensor181() {
  RangeSensor s;
  s.geometry = ScanGeometry::centered(181, M_PI);
  s.range_max = 30.0;
  return s;
}

/** The pose of `b` in `a`'s frame as (x, y, theta). */
Eigen::Vector3d relative(const Pose2& a, const Pose2& b) {
  const Pose2 r = simulation::relativePose(a, b);
  return Eigen::Vector3d(r.x, r.y, r.theta);
}

/** The beams inside the detector's targets. */
std::set<std::size_t> targetBeams(const MovedReturns& moved) {
  std::set<std::size_t> beams;
  for (const RestorationTarget& t : moved.targets) {
    EXPECT_EQ(t.reason, TargetReason::kMoved);
    for (std::size_t i = t.first; i <= t.last; ++i) beams.insert(i);
  }
  return beams;
}

/** Every beam of `on` is a target, and every target lies within `slack` beams of one of `on`. */
void expectTargetsAre(const std::set<std::size_t>& targets, const std::vector<std::size_t>& on, std::size_t slack) {
  ASSERT_FALSE(on.empty());
  for (std::size_t i : on) EXPECT_TRUE(targets.count(i)) << "beam " << i << " on the moved object is not a target";
  for (std::size_t i : targets) {
    const bool near = std::any_of(on.begin(), on.end(), [&](std::size_t j) { return (i > j ? i - j : j - i) <= slack; });
    EXPECT_TRUE(near) << "beam " << i << " is a target but more than " << slack << " beams from the moved object";
  }
}

// The reference pose and a current pose 0.2 m / 3 deg away, as a robot moving between two scans.
const Pose2 kReferencePose{0.0, 0.0, 0.0};
const Pose2 kCurrentPose{0.2, -0.1, 3.0 * test::kDeg};

/** The room with a person 3 m ahead in the reference scan only (the person walked away), both scans cast. */
struct PersonWalkedAway {
  Scene room = test::roomScene();
  Scene with_person = withPerson(room);
  RangeSensor sensor = sensor181();
  PolarScan reference = simulation::castScan(with_person, kReferencePose, sensor);
  PolarScan current = simulation::castScan(room, kCurrentPose, sensor);

  static Scene withPerson(Scene scene) {
    test::addPerson(scene, {3.0, 0.5});
    return scene;
  }
};

TEST(MovedReturns, LegsAtThreeMetresAreTargetsThoughTooSmallForEquation13) {
  const PersonWalkedAway scene;
  const Scene& room = scene.room;
  const Scene& with_person = scene.with_person;
  const RangeSensor& sensor = scene.sensor;
  const PolarScan& reference = scene.reference;
  const PolarScan& current = scene.current;
  MovedReturnDetector detector;
  const MovedReturns& moved =
      detector.detect(reference, current, relative(kReferencePose, kCurrentPose), Eigen::Matrix3d::Zero());
  // A leg of 0.13 m at 3 m is 2-3 beams of 1 deg: below Eq. (13)'s c1 N = 6.3, which cannot see it.
  const std::vector<std::size_t> on = test::beamsOn(with_person, room, kReferencePose, sensor);
  ASSERT_LT(on.size(), 7u);
  ScanRestorer paper;
  paper.restore(reference);
  for (const RestorationTarget& t : paper.getDiagnostics().targets)
    for (std::size_t i : on) EXPECT_FALSE(t.first <= i && i <= t.last) << "Eq. (13)-(14) took leg beam " << i;
  expectTargetsAre(targetBeams(moved), on, 0);
  // Nothing moved in the current scan: the person is gone, and the reference saw the same walls.
  EXPECT_TRUE(detector.detect(current, reference, relative(kCurrentPose, kReferencePose), Eigen::Matrix3d::Zero())
                  .targets.empty());
}

TEST(MovedReturns, TheRestorerTakesTheDetectorsSegmentationAndRestoresTheSame) {
  const PersonWalkedAway scene;
  const PolarScan& reference = scene.reference;
  const PolarScan& current = scene.current;
  MovedReturnDetector detector;
  const MovedReturns moved =
      detector.detect(reference, current, relative(kReferencePose, kCurrentPose), Eigen::Matrix3d::Zero());
  ASSERT_FALSE(moved.targets.empty());
  ScanRestorer own, shared;
  const ScanPoints expected = own.restore(reference, moved.targets);
  const ScanPoints& got = shared.restore(reference, moved.targets, detector.getSegmentation());
  ASSERT_EQ(got.size(), expected.size());
  std::size_t restored = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    restored += own.getDiagnostics().restored[i];
    for (int c = 0; c < 2; ++c) {
      if (!(std::isnan(got[i][c]) && std::isnan(expected[i][c]))) {
        EXPECT_EQ(got[i][c], expected[i][c]) << "beam " << i;
      }
    }
  }
  EXPECT_GT(restored, 0u);
  EXPECT_EQ(shared.getDiagnostics().restored, own.getDiagnostics().restored);
  // Nothing moved: no segmentation is left over from the scan before, and a wrong one is refused.
  ASSERT_TRUE(detector.detect(current, reference, relative(kCurrentPose, kReferencePose), Eigen::Matrix3d::Zero())
                  .targets.empty());
  EXPECT_TRUE(detector.getSegmentation().segment_index.empty());
  EXPECT_THROW(shared.restore(reference, moved.targets, detector.getSegmentation()), std::invalid_argument);
  ScanPoints points;
  toScanPoints(reference, points);
  ScanSegmentation broken;
  segmentScan(reference, points, ScanRestorer().getParameters().segmentation, broken);  // the right sizes
  ASSERT_FALSE(broken.segments.empty());
  broken.segments.back().last = reference.ranges.size();  // one beam past the scan
  EXPECT_THROW(shared.restore(reference, moved.targets, broken), std::invalid_argument);
  broken.segments.back().last = broken.segments.back().first;
  broken.segment_index.front() = static_cast<int>(broken.segments.size());  // no such segment
  EXPECT_THROW(shared.restore(reference, moved.targets, broken), std::invalid_argument);
}

TEST(MovedReturns, APersonTouchingTheWallComesOffTheWall) {
  Scene room = test::roomScene();
  Scene with_person = room;
  // Both legs touch the side wall y = -4 m (centres 0.065 m off it), 0.25 m apart along it, 5 m away.
  with_person.discs.push_back({{3.0, -4.0 + test::kLegRadius}, test::kLegRadius});
  with_person.discs.push_back({{3.25, -4.0 + test::kLegRadius}, test::kLegRadius});
  RangeSensor sensor = sensor181();
  sensor.geometry = ScanGeometry::centered(361, M_PI);  // 0.5 deg: a leg 5 m away is 3 beams
  const PolarScan reference = simulation::castScan(with_person, kReferencePose, sensor);
  const PolarScan current = simulation::castScan(room, kCurrentPose, sensor);
  MovedReturnDetector detector;
  const MovedReturns& moved =
      detector.detect(reference, current, relative(kReferencePose, kCurrentPose), Eigen::Matrix3d::Zero());
  // Beams that stand off the wall by more than the 0.1 m margin are moved; the widening by one beam takes
  // the leg edges closer to the wall; the wall beside the legs stays.
  const std::vector<std::size_t> off_wall =
      test::beamsOn(with_person, room, kReferencePose, sensor, detector.getParameters().min_margin);
  const std::vector<std::size_t> on_legs = test::beamsOn(with_person, room, kReferencePose, sensor);
  const std::set<std::size_t> targets = targetBeams(moved);
  for (std::size_t i : off_wall) EXPECT_TRUE(targets.count(i)) << "leg beam " << i;
  expectTargetsAre(targets, on_legs, detector.getParameters().widen);
  EXPECT_LT(targets.size(), on_legs.size() + 2 * detector.getParameters().widen * 2 + 1);
}

TEST(MovedReturns, ADoorThatOpensIsATargetInBothScans) {
  // A 0.9 m door in the wall y = 5 m in front of the sensor, closed at the reference scan, open by 60 deg
  // (swung towards the sensor) at the current one; a room wall 3 m behind the doorway.
  Scene base;
  base.walls.push_back({{-6.0, 5.0}, {-0.45, 5.0}});
  base.walls.push_back({{0.45, 5.0}, {6.0, 5.0}});
  base.walls.push_back({{-6.0, 8.0}, {6.0, 8.0}});
  const Eigen::Vector2d hinge(0.45, 5.0);
  Scene closed = base, open = base;
  closed.walls.push_back({hinge, {-0.45, 5.0}});
  const double a = M_PI + 60.0 * test::kDeg;  // leaf direction, from the hinge
  open.walls.push_back({hinge, hinge + 0.9 * Eigen::Vector2d(std::cos(a), std::sin(a))});
  const Pose2 reference_pose{0.0, 0.0, M_PI / 2.0};
  const Pose2 current_pose{0.15, 0.2, M_PI / 2.0 - 4.0 * test::kDeg};
  const RangeSensor sensor = sensor181();
  const PolarScan reference = simulation::castScan(closed, reference_pose, sensor);
  const PolarScan current = simulation::castScan(open, current_pose, sensor);
  MovedReturnDetector detector;
  // The closed leaf: the current scan looks through the doorway to the room wall behind it.
  const MovedReturns ref_moved =
      detector.detect(reference, current, relative(reference_pose, current_pose), Eigen::Matrix3d::Zero());
  const std::set<std::size_t> ref_targets = targetBeams(ref_moved);
  const std::vector<std::size_t> closed_leaf = test::beamsOn(closed, base, reference_pose, sensor, 0.3);
  ASSERT_GE(closed_leaf.size(), 5u);
  // Near the hinge the open leaf passes within the margin of the closed one (static evidence), and the
  // open leaf hides part of the closed one from the current scan (no evidence); every moved beam is taken.
  std::size_t taken = 0;
  for (std::size_t i : closed_leaf) {
    taken += ref_targets.count(i);
    if (ref_moved.evidence[i] == ReturnEvidence::kMoved) {
      EXPECT_TRUE(ref_targets.count(i)) << "closed-leaf beam " << i;
    }
  }
  EXPECT_GE(taken, closed_leaf.size() / 2) << "of " << closed_leaf.size() << " closed-leaf beams";
  // No target strays from the leaf: the wall on both sides of the doorway stays.
  for (std::size_t i : ref_targets)
    EXPECT_TRUE(i + 1 >= closed_leaf.front() && i <= closed_leaf.back() + 1) << "target beam " << i;
  // The open leaf stands where the reference scan saw through to the closed door.
  const MovedReturns cur_moved =
      detector.detect(current, reference, relative(current_pose, reference_pose), Eigen::Matrix3d::Zero());
  const std::vector<std::size_t> open_leaf = test::beamsOn(open, base, current_pose, sensor, 0.3);
  ASSERT_GE(open_leaf.size(), 3u);
  const std::set<std::size_t> cur_targets = targetBeams(cur_moved);
  for (std::size_t i : open_leaf) EXPECT_TRUE(cur_targets.count(i)) << "open-leaf beam " << i;
}

TEST(MovedReturns, APostAndChairLegsThatBothScansSeeStay) {
  Scene scene = test::roomScene();
  scene.discs.push_back({{2.5, -0.8}, 0.05});  // a post
  for (const Eigen::Vector2d& leg : {Eigen::Vector2d(1.8, 1.0), Eigen::Vector2d(1.8, 1.4), Eigen::Vector2d(2.2, 1.0),
                                     Eigen::Vector2d(2.2, 1.4)})
    scene.discs.push_back({leg, 0.02});  // chair legs
  const RangeSensor sensor = sensor181();
  const PolarScan reference = simulation::castScan(scene, kReferencePose, sensor);
  const PolarScan current = simulation::castScan(scene, kCurrentPose, sensor);
  // Both scans agree on the small objects: static evidence, no target.
  const std::vector<std::size_t> small = test::beamsOn(scene, test::roomScene(), kReferencePose, sensor);
  ASSERT_GE(small.size(), 3u);
  MovedReturnDetector detector;
  const MovedReturns& ref_moved =
      detector.detect(reference, current, relative(kReferencePose, kCurrentPose), Eigen::Matrix3d::Zero());
  EXPECT_TRUE(ref_moved.targets.empty()) << ref_moved.targets.size() << " targets, first at beam "
                                         << ref_moved.targets.front().first;
  EXPECT_EQ(ref_moved.moved_count, 0u);
  for (std::size_t i : small) EXPECT_EQ(ref_moved.evidence[i], ReturnEvidence::kStatic) << "beam " << i;
  const MovedReturns& cur_moved =
      detector.detect(current, reference, relative(kCurrentPose, kReferencePose), Eigen::Matrix3d::Zero());
  EXPECT_TRUE(cur_moved.targets.empty());
}

TEST(MovedReturns, AWrongPoseWidensTheMarginThroughTheCovariance) {
  // With the current pose 0.15 m off along the back wall's normal, wall returns look moved; a covariance
  // that says the pose is that uncertain keeps them static.
  const Scene room = test::roomScene();
  const RangeSensor sensor = sensor181();
  const PolarScan reference = simulation::castScan(room, kReferencePose, sensor);
  const PolarScan current = simulation::castScan(room, kCurrentPose, sensor);
  Eigen::Vector3d wrong = relative(kReferencePose, kCurrentPose);
  wrong.x() += 0.15;  // believed 0.15 m closer to the back wall: its rays seem to reach past it
  MovedReturnDetector detector;
  EXPECT_GT(detector.detect(reference, current, wrong, Eigen::Matrix3d::Zero()).moved_count, 10u);
  const Eigen::Matrix3d uncertain = Eigen::Vector3d(0.06 * 0.06, 0.06 * 0.06, 1e-6).asDiagonal();
  EXPECT_EQ(detector.detect(reference, current, wrong, uncertain).moved_count, 0u);
}

TEST(MovedReturns, BadParametersAndScansNameTheField) {
  const RangeSensor sensor = sensor181();
  const PolarScan scan = simulation::castScan(test::roomScene(), kReferencePose, sensor);
  MovedReturnParameters p;
  p.neighbour_beams = 0;
  MovedReturnDetector detector(p);
  try {
    detector.detect(scan, scan, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
    FAIL() << "neighbour_beams 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("neighbour_beams"), std::string::npos) << e.what();
  }
  detector.setParameters(MovedReturnParameters());
  EXPECT_THROW(detector.detect(scan, scan, Eigen::Vector3d(NAN, 0, 0), Eigen::Matrix3d::Zero()), std::invalid_argument);
  PolarScan broken = scan;
  broken.ranges.pop_back();
  EXPECT_THROW(detector.detect(broken, scan, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()), ScanModelError);
}

}  // namespace
}  // namespace polarscan
