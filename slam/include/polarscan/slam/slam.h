#pragma once

#include <cstddef>
#include <vector>

#include <polarscan/slam/keyframe_odometry.h>
#include <polarscan/slam/loop_closure.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/pose_graph.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of the whole SLAM system, one struct per stage. */
struct SlamConfig {
  OdometryConfig odometry;
  LoopClosureConfig loop_closure;
  PoseGraphConfig pose_graph;
  /** \brief Search loop closures at all; default true (false: keyframe odometry only). */
  bool loop_closures = true;
  /** \brief Optimise the graph after this many new keyframes that brought closures [keyframes]; the
    * estimate the next candidates are picked and verified from; default 10; range >= 1. A final
    * optimisation always runs in finish(). */
  std::size_t optimize_every = 10;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief Seconds spent in each stage (steady clock). */
struct SlamTiming {
  double matching = 0.0;      ///< odometry: every scan against its keyframe
  double loop_search = 0.0;   ///< candidates and their verification
  double optimization = 0.0;  ///< Ceres
};

/** \brief Keyframe odometry plus loop closures in a Ceres pose graph (Lee et al. 2013 Section 4.2's use of
  * PSM for SLAM): feed scans in order with add(), call finish(), read trajectory() or keyframes().
  *
  * \code
  * polarscan::slam::Slam slam;
  * for (const auto& frame : frames) slam.add(frame);
  * slam.finish();
  * for (const auto& pose : slam.trajectory()) ...
  * \endcode
  */
class Slam {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit Slam(const SlamConfig& config = SlamConfig());

  /** \brief Pose of the first scan [m, m, rad]; default 0. Only before the first add(). */
  void setOrigin(const Pose2& origin) { odometry_.setOrigin(origin); }
  /** \brief Tracks one scan; on a new keyframe adds it to the graph and searches closures. */
  void add(const ScanFrame& frame);
  /** \brief Adds a closure found elsewhere (place recognition, a user) between existing keyframes; it gets
    * the closures' robust loss like the verified ones and is optimised on the next finish().
    * \throws std::invalid_argument for an unknown keyframe or a covariance that is not positive definite. */
  void addClosure(const LoopClosure& closure);
  /** \brief Final optimisation (when closures came in since the last one). */
  void finish();

  /** \brief World poses of all scans added, from the (optimised) keyframe poses. */
  std::vector<Pose2> trajectory() const { return odometry_.trajectory(); }
  const std::vector<Keyframe>& keyframes() const { return odometry_.keyframes(); }
  const std::vector<PoseConstraint>& odometryConstraints() const { return odometry_.constraints(); }
  /** \brief The accepted loop closures. */
  const std::vector<LoopClosure>& closures() const { return closures_; }
  const LoopClosureStats& closureStats() const { return detector_.stats(); }
  const KeyframeOdometry& odometry() const { return odometry_; }
  const PoseGraph& graph() const { return graph_; }
  const SlamTiming& timing() const { return timing_; }
  std::size_t optimizations() const { return optimizations_; }

 private:
  void optimize();

  SlamConfig config_;
  KeyframeOdometry odometry_;
  LoopClosureDetector detector_;
  PoseGraph graph_;
  std::vector<LoopClosure> closures_;
  /** \brief closures_ before this index were checked against an optimised graph (LoopClosureDetector::confirm). */
  std::size_t unchecked_ = 0;
  SlamTiming timing_;
  std::size_t pending_ = 0;
  std::size_t optimizations_ = 0;
};

/** \brief The occupancy grid of the keyframes' scans at their current poses: the map of `polarscan slam`.
  * \throws std::invalid_argument as OccupancyGrid for a config out of range or an extent too large. */
OccupancyGrid keyframeMap(const Slam& slam, const OccupancyGridConfig& config = OccupancyGridConfig());

}  // namespace slam
}  // namespace polarscan
