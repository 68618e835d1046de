// The wide basin and the branch-and-bound closures on a simulated building: two blocks, a figure-eight path
// driven twice with keyframes 1 m (or 30 deg) apart, people walking, and wheel odometry that drifts by
// metres, as in the Radish keyframe logs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <polarscan/simulation/ray_caster.h>
#include <polarscan/slam/slam.h>
#include <polarscan/slam/trajectory_metrics.h>

namespace polarscan {
namespace slam {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRangeNoise = 0.01;  // [m]
constexpr double kStep = 1.0;         // [m] between keyframes
constexpr std::size_t kBlindFrom = 15;    // the first keyframe of the blind stretch
constexpr std::size_t kBlindLength = 30;  // its keyframes

simulation::Scene building(double time) {
  simulation::Scene s;
  const auto box = [&s](double x0, double y0, double x1, double y1) {
    const std::vector<Eigen::Vector2d> c{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (std::size_t i = 0; i < 4; ++i) s.walls.push_back({c[i], c[(i + 1) % 4]});
  };
  box(-14, -6, 14, 6);   // the hall
  box(-10, -2, -3, 2);   // two blocks: a figure-eight around them
  box(3, -2, 10, 2);
  box(-13, 4.5, -12, 5.5);  // cabinets and pillars: features along the walls
  box(6, -5.5, 7.5, -4.8);
  box(-1, 4.8, 0.2, 6);
  s.discs.push_back({{0.0, -4.5}, 0.3});
  s.discs.push_back({{12.5, 4.0}, 0.25});
  s.discs.push_back({{-12.5, -4.5}, 0.3});
  // Walkers: legs pacing along the aisles, elsewhere at every scan.
  for (int w = 0; w < 6; ++w) {
    const double phase = 0.7 * w + 0.35 * time;
    const Eigen::Vector2d centre(-11.0 + 4.4 * w + 2.5 * std::sin(phase), (w % 2 ? 4.0 : -4.0) + 0.6 * std::cos(phase));
    s.discs.push_back({centre + Eigen::Vector2d(0.12, 0.0), 0.08});
    s.discs.push_back({centre - Eigen::Vector2d(0.12, 0.0), 0.08});
  }
  return s;
}

struct Run {
  std::vector<ScanFrame> frames;
  std::vector<Pose2> truth;
  std::vector<Pose2> odometry;
};

/** The figure-eight twice (left block anticlockwise, right block clockwise), 1 m steps on the straights
  * and 30 deg steps in the corners; wheel odometry with 3 % distance noise, 2 deg noise and a 1 deg bias per
  * step, and a blind stretch in the first lap that leaves metres of drift. */
const Run& run() {
  static const Run r = [] {
    const std::vector<Eigen::Vector2d> corners{{0, -4}, {-12, -4}, {-12, 4}, {0, 4}, {12, 4}, {12, -4}};
    std::vector<Pose2> path;
    for (int lap = 0; lap < 2; ++lap)
      for (std::size_t c = 0; c < corners.size(); ++c) {
        const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % corners.size()];
        const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
        if (!path.empty())  // turn in place in 30 deg steps
          for (double turn = wrapAngle(heading - path.back().z()); std::abs(turn) > 1e-9;) {
            const double d = std::copysign(std::min(std::abs(turn), 30.0 * kDeg), turn);
            path.emplace_back(a.x(), a.y(), wrapAngle(path.back().z() + d));
            turn -= d;
          }
        const int n = static_cast<int>(std::round((b - a).norm() / kStep));
        for (int i = 0; i < n; ++i) path.emplace_back(a.x() + (b - a).x() * i / n, a.y() + (b - a).y() * i / n, heading);
      }
    Run out;
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 1.0);
    simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, kRangeNoise);
    sensor.range_max = 30.0;
    Pose2 odometry = path.front();
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (i > 0) {
        Pose2 delta = between(path[i - 1], path[i]);
        delta.x() += 0.03 * std::abs(delta.x()) * noise(rng);
        delta.y() += 0.01 * noise(rng);
        delta.z() += 2.0 * kDeg * noise(rng) + 1.0 * kDeg;
        odometry = compose(odometry, delta);
      }
      ScanFrame f;
      f.timestamp = static_cast<double>(i);
      f.scan = simulation::castScan(building(f.timestamp), {path[i].x(), path[i].y(), path[i].z()}, sensor, &rng);
      // Blind for kBlindLength keyframes of the first lap (a crowd around the scanner): the odometry alone carries the
      // pose there, and its drift stays until a loop closes.
      if (i >= kBlindFrom && i < kBlindFrom + kBlindLength) std::fill(f.scan.ranges.begin(), f.scan.ranges.end(), NAN);
      f.odometry = odometry;
      out.frames.push_back(f);
      out.truth.push_back(path[i]);
      out.odometry.push_back(odometry);
    }
    return out;
  }();
  return r;
}

double slamAte(bool wide_basin, double closure_search_sigma) {
  SlamConfig config;
  config.odometry.wide_basin.enabled = wide_basin;
  config.loop_closure.guess_search_sigma = closure_search_sigma;
  Slam slam(config);
  slam.setOrigin(run().truth.front());
  for (const auto& f : run().frames) slam.add(f);
  slam.finish();
  return absoluteTrajectoryError(slam.trajectory(), run().truth).rmse;
}

// The bound: the scans fix the poses to a few range-noise widths, and the closure search's 10 cm grid is
// refined by PSM; an ATE within two closure-grid cells (0.2 m) means every loop closed. The wheel odometry
// is metres off by then.
constexpr double kAteBound = 2.0 * 0.1;

TEST(SlamBuilding, WideBasinAndBranchAndBoundClosuresCloseLoopsAfterMetresOfDrift) {
  const double odometry = absoluteTrajectoryError(run().odometry, run().truth).rmse;
  ASSERT_GT(odometry, 10.0 * kAteBound) << "the simulated odometry must drift by metres";
  const double full = slamAte(true, LoopClosureConfig().guess_search_sigma);
  EXPECT_LT(full, kAteBound) << "wheel odometry ATE " << odometry << " m";
  // Without the branch and bound (PSM from the graph's guess only), the loops stay open; without the wide
  // basin too.
  const double no_search = slamAte(true, std::numeric_limits<double>::infinity());
  const double neither = slamAte(false, std::numeric_limits<double>::infinity());
  EXPECT_GT(no_search, kAteBound);
  EXPECT_GT(neither, kAteBound);
  RecordProperty("ate_m", std::to_string(odometry) + " odometry, " + std::to_string(full) + " slam, " +
                              std::to_string(no_search) + " without branch and bound, " + std::to_string(neither) +
                              " without either");
}

}  // namespace
}  // namespace slam
}  // namespace polarscan
