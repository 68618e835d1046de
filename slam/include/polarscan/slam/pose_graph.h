#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <polarscan/slam/keyframe_odometry.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of the pose graph optimisation. */
struct PoseGraphConfig {
  /** \brief Scale of the Cauchy loss on loop closures, in standard deviations of their whitened residual
    * [sigma]; default 1 (a closure 3 sigma off weighs 10x less than a consistent one); range > 0. */
  double closure_loss_scale = 1.0;
  /** \brief Levenberg-Marquardt iteration limit per optimisation; default 50; range >= 1. */
  int max_iterations = 50;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief What one optimisation did. */
struct PoseGraphSummary {
  bool usable = false;          ///< Ceres returned a usable solution (the poses were updated)
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

/** \brief A 2D pose graph: one node per keyframe, one relative pose factor per PoseConstraint, weighted by
  * the inverse of its covariance (PSM's, Diosi & Kleeman 2007 Section 3.4), optimised with Ceres Solver.
  * Odometry constraints use a squared loss; loop closures a Cauchy loss, so that a wrong closure that
  * passed the gates pulls with a bounded force and cannot bend the map. The first node is fixed.
  */
class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphConfig& config = PoseGraphConfig());

  /** \brief Adds a node \return its index. */
  std::size_t addNode(const Pose2& pose);
  /** \brief Adds a constraint between existing nodes; `closure` selects the robust loss.
    * \throws std::invalid_argument for an unknown node or a covariance that is not positive definite. */
  void addConstraint(const PoseConstraint& constraint, bool closure);

  /** \brief Optimises all nodes (the first one stays fixed). */
  PoseGraphSummary optimize();

  const std::vector<Pose2>& poses() const { return poses_; }
  void setPose(std::size_t node, const Pose2& pose) { poses_[node] = pose; }
  std::size_t nodeCount() const { return poses_.size(); }
  std::size_t constraintCount() const { return edges_.size(); }

  /** \brief The whitened residual norm of a constraint at the current poses [sigma]. */
  double whitenedResidual(const PoseConstraint& constraint) const;

 private:
  struct Edge {
    PoseConstraint constraint;
    Eigen::Matrix3d sqrt_information;
    bool closure;
  };
  PoseGraphConfig config_;
  std::vector<Pose2> poses_;
  std::vector<Edge> edges_;
};

}  // namespace slam
}  // namespace polarscan
