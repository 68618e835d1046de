#pragma once
// A simulated loop: a robot drives twice around the block in the middle of a room, with drifting odometry.

#include <cmath>
#include <random>
#include <vector>

#include <polarscan/simulation/ray_caster.h>
#include <polarscan/slam/scan_frame.h>

namespace polarscan {
namespace test {

/** \brief A 16 x 10 m room with a 8 x 3 m block in its middle and a few pillars and boxes (features). */
inline simulation::Scene loopRoom() {
  simulation::Scene s;
  const auto box = [&s](double x0, double y0, double x1, double y1) {
    const std::vector<Eigen::Vector2d> c{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (std::size_t i = 0; i < 4; ++i) s.walls.push_back({c[i], c[(i + 1) % 4]});
  };
  box(-8, -5, 8, 5);
  box(-4, -1.5, 4, 1.5);
  box(-7.5, 3.8, -6.6, 4.6);
  box(5.8, -4.6, 7.2, -4.0);
  box(1.0, 4.2, 1.6, 5.0);
  s.discs.push_back({{-6.5, -3.5}, 0.3});
  s.discs.push_back({{6.2, 3.4}, 0.25});
  s.discs.push_back({{-1.0, -4.3}, 0.2});
  s.discs.push_back({{2.5, 3.0}, 0.15});
  return s;
}

/** \brief A loop of `laps` laps around the block at 0.1 m per scan, truth and drifting odometry. */
struct SimulatedRun {
  std::vector<slam::ScanFrame> frames;  ///< odometry = drifting
  std::vector<slam::Pose2> truth;
};

inline SimulatedRun simulateLoop(int laps, unsigned seed) {
  const simulation::Scene scene = loopRoom();
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(SensorModel::kSickLms200_181, 0.01);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  // The path: a rounded rectangle 3 m out from the block (x in [-6, 6], y in [-3.25, 3.25]).
  std::vector<slam::Pose2> waypoints;
  const double step = 0.1;
  const std::vector<Eigen::Vector2d> corners{{-6, -3.25}, {6, -3.25}, {6, 3.25}, {-6, 3.25}};
  for (int lap = 0; lap < laps; ++lap)
    for (std::size_t c = 0; c < 4; ++c) {
      const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % 4];
      const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
      const int n = static_cast<int>(std::round((b - a).norm() / step));
      for (int i = 0; i < n; ++i) waypoints.emplace_back(a.x() + (b - a).x() * i / n, a.y() + (b - a).y() * i / n, heading);
    }
  SimulatedRun run;
  slam::Pose2 odometry = waypoints.front();
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const slam::Pose2& p = waypoints[i];
    if (i > 0) {
      slam::Pose2 delta = slam::between(waypoints[i - 1], p);
      // 2 % of the distance and 0.5 deg per scan of bias-free noise plus a small rotation bias: drift.
      delta.x() += 0.02 * std::abs(delta.x()) * noise(rng);
      delta.y() += 0.01 * noise(rng) * step;
      delta.z() += 0.3 * M_PI / 180.0 * noise(rng) * std::abs(delta.z()) + 0.05 * M_PI / 180.0;
      odometry = slam::compose(odometry, delta);
    }
    slam::ScanFrame f;
    f.timestamp = 0.1 * static_cast<double>(i);
    f.scan = simulation::castScan(scene, {p.x(), p.y(), p.z()}, sensor, &rng);
    f.odometry = odometry;
    run.frames.push_back(f);
    run.truth.push_back(p);
  }
  return run;
}

}  // namespace test
}  // namespace polarscan
