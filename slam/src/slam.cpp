#include <polarscan/slam/slam.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

void SlamConfig::validate() const {
  odometry.validate();
  loop_closure.validate();
  pose_graph.validate();
  if (optimize_every < 1) throw std::invalid_argument("slam optimize_every must be >= 1");
}

Slam::Slam(const SlamConfig& config)
    : config_((config.validate(), config)),
      odometry_(config.odometry),
      detector_(config.loop_closure),
      graph_(config.pose_graph) {}

void Slam::add(const ScanFrame& frame) {
  const auto start = Clock::now();
  const bool keyframe = odometry_.add(frame);
  timing_.matching += since(start);
  if (!keyframe) return;
  const auto& keyframes = odometry_.keyframes();
  graph_.addNode(keyframes.back().pose);
  if (keyframes.size() > 1) {
    const PoseConstraint& c = odometry_.constraints().back();
    graph_.addConstraint(c, c.disputed);
    if (c.disputed) graph_.addConstraint({c.from, c.to, c.odometry, c.odometry_covariance, false}, true);
  }
  if (!config_.loop_closures) return;
  const auto search = Clock::now();
  const std::vector<LoopClosure> found = detector_.detect(keyframes, odometry_.constraints());
  for (const LoopClosure& c : found) {
    graph_.addConstraint(c.constraint, true);
    closures_.push_back(c);
  }
  timing_.loop_search += since(search);
  if (!found.empty() && ++pending_ >= config_.optimize_every) optimize();
}

void Slam::optimize() {
  const auto start = Clock::now();
  const PoseGraphSummary summary = graph_.optimize();
  if (summary.usable) {
    odometry_.setKeyframePoses(graph_.poses());
    detector_.posesChanged();
    // The closures since the last optimisation that the optimised graph agrees with.
    for (; unchecked_ < closures_.size(); ++unchecked_)
      if (graph_.whitenedResidual(closures_[unchecked_].constraint) <= config_.loop_closure.confirm_residual)
        detector_.confirm(closures_[unchecked_].constraint);
  }
  pending_ = 0;
  ++optimizations_;
  timing_.optimization += since(start);
}

void Slam::addClosure(const LoopClosure& closure) {
  graph_.addConstraint(closure.constraint, true);
  closures_.push_back(closure);
  ++pending_;
}

void Slam::finish() {
  if (pending_ > 0) optimize();
}

OccupancyGrid keyframeMap(const Slam& slam, const OccupancyGridConfig& config) {
  std::vector<PolarScan> scans;
  std::vector<Pose2> poses;
  for (const Keyframe& k : slam.keyframes()) {
    scans.push_back(k.scan);
    poses.push_back(k.pose);
  }
  OccupancyGrid grid(config);
  grid.build(scans, poses);
  return grid;
}

}  // namespace slam
}  // namespace polarscan
