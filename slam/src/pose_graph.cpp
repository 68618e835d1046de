#include <polarscan/slam/pose_graph.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <ceres/ceres.h>

namespace polarscan {
namespace slam {

namespace {

/** \brief r = L^T (between(a, b) - z), L L^T the information of the measurement z. */
struct RelativePoseFactor {
  RelativePoseFactor(const Pose2& measured, const Eigen::Matrix3d& sqrt_information)
      : measured_(measured), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T c = cos(a[2]), s = sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T d_theta = b[2] - a[2] - T(measured_.z());
    Eigen::Matrix<T, 3, 1> e(c * dx + s * dy - T(measured_.x()), -s * dx + c * dy - T(measured_.y()),
                             atan2(sin(d_theta), cos(d_theta)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

  Pose2 measured_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace

void PoseGraphConfig::validate() const {
  if (!(closure_loss_scale > 0.0) || !std::isfinite(closure_loss_scale))
    throw std::invalid_argument("pose graph closure_loss_scale = " + std::to_string(closure_loss_scale) + " must be > 0");
  if (max_iterations < 1)
    throw std::invalid_argument("pose graph max_iterations = " + std::to_string(max_iterations) + " must be >= 1");
}

PoseGraph::PoseGraph(const PoseGraphConfig& config) : config_(config) { config_.validate(); }

std::size_t PoseGraph::addNode(const Pose2& pose) {
  poses_.push_back(pose);
  return poses_.size() - 1;
}

void PoseGraph::addConstraint(const PoseConstraint& constraint, bool closure) {
  if (constraint.from >= poses_.size() || constraint.to >= poses_.size() || constraint.from == constraint.to)
    throw std::invalid_argument("pose graph constraint " + std::to_string(constraint.from) + " -> " +
                                std::to_string(constraint.to) + " does not join two of the " +
                                std::to_string(poses_.size()) + " nodes");
  const Eigen::LLT<Eigen::Matrix3d> positive(constraint.covariance);
  const Eigen::LLT<Eigen::Matrix3d> llt(constraint.covariance.inverse());
  if (!constraint.covariance.allFinite() || positive.info() != Eigen::Success || llt.info() != Eigen::Success ||
      !llt.matrixL().toDenseMatrix().allFinite())
    throw std::invalid_argument("pose graph constraint " + std::to_string(constraint.from) + " -> " +
                                std::to_string(constraint.to) + ": covariance is not positive definite");
  // information = L L^T, so |L^T e|^2 = e^T information e.
  edges_.push_back({constraint, llt.matrixL().transpose(), closure});
}

double PoseGraph::whitenedResidual(const PoseConstraint& constraint) const {
  const Eigen::LLT<Eigen::Matrix3d> llt(constraint.covariance.inverse());
  const RelativePoseFactor f(constraint.relative, llt.matrixL().transpose());
  Eigen::Vector3d r;
  f(poses_[constraint.from].data(), poses_[constraint.to].data(), r.data());
  return r.norm();
}

PoseGraphSummary PoseGraph::optimize() {
  PoseGraphSummary out;
  if (poses_.size() < 2 || edges_.empty()) {
    out.usable = true;
    return out;
  }
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::CauchyLoss closure_loss(config_.closure_loss_scale);
  for (const Edge& e : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseFactor, 3, 3, 3>(
        new RelativePoseFactor(e.constraint.relative, e.sqrt_information));
    problem.AddResidualBlock(cost, e.closure ? &closure_loss : nullptr, poses_[e.constraint.from].data(),
                             poses_[e.constraint.to].data());
  }
  problem.SetParameterBlockConstant(poses_.front().data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = config_.max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  const std::vector<Pose2> before = poses_;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.usable = summary.IsSolutionUsable();
  for (const Pose2& p : poses_) out.usable = out.usable && p.allFinite();
  if (!out.usable) poses_ = before;  // never a NaN pose
  for (Pose2& p : poses_) p.z() = wrapAngle(p.z());
  out.iterations = static_cast<int>(summary.iterations.size());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  return out;
}

}  // namespace slam
}  // namespace polarscan
