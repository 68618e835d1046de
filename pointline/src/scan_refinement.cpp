#include <polarscan/pointline/scan_refinement.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include <polarscan/common/angle.h>
#include <polarscan/common/parameter_range.h>

namespace polarscan {

void RefinementConfig::validate() const {
  const auto fail = [](const char* name, double value, const char* range) {
    throwOutOfRange("refinement", name, value, range);
  };
  if (max_iterations < 1) fail("max_iterations", static_cast<double>(max_iterations), ">= 1");
  if (!(max_range > 0.0)) fail("max_range", max_range, "> 0");
  if (!(max_distance > 0.0)) fail("max_distance", max_distance, "> 0");
  if (!(loss_scale > 0.0)) fail("loss_scale", loss_scale, "> 0");
  if (!(min_inliers >= 0.0 && min_inliers <= 1.0)) fail("min_inliers", min_inliers, "0 to 1");
  if (!(max_correction_translation > 0.0)) fail("max_correction_translation", max_correction_translation, "> 0");
  if (!(max_correction_rotation > 0.0)) fail("max_correction_rotation", max_correction_rotation, "> 0");
  if (!(step_tolerance > 0.0)) fail("step_tolerance", step_tolerance, "> 0");
  if (!(degeneracy_ratio >= 0.0 && degeneracy_ratio < 1.0)) fail("degeneracy_ratio", degeneracy_ratio, "0 to < 1");
}

namespace {

/** \brief The weighted normal equations of the point-to-line distances at one pose. */
struct NormalEquations {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double weighted_squares = 0.0;
  double weights = 0.0;
  std::size_t inliers = 0;
  /** \brief The Cauchy cost, every return without a line within max_distance counted at max_distance (so
    * that costs at different poses compare). */
  double cost = 0.0;
};

NormalEquations linearise(const LineField& map, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& pose,
                          const RefinementConfig& config) {
  NormalEquations out;
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const double s2 = config.loss_scale * config.loss_scale;
  const auto cauchy = [s2](double r) { return 0.5 * s2 * std::log1p(r * r / s2); };
  const double outside = cauchy(config.max_distance);
  out.cost = outside * static_cast<double>(points.size());
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d rotated(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    const Eigen::Vector2d q = rotated + pose.head<2>();
    const std::optional<MapLine> line = map.line(q);
    if (!line) continue;
    const double r = line->normal.dot(q - line->centroid);
    if (!(std::abs(r) <= config.max_distance)) continue;
    const double w = 1.0 / (1.0 + r * r / s2);  // Cauchy (IRLS weight)
    // d r / d(x, y, theta) = (n_x, n_y, n^T dR/dtheta p), dR/dtheta p = (-rotated_y, rotated_x).
    const Eigen::Vector3d j(line->normal.x(), line->normal.y(), line->normal.x() * -rotated.y() + line->normal.y() * rotated.x());
    out.h += w * j * j.transpose();
    out.g += w * r * j;
    out.weighted_squares += w * r * r;
    out.weights += w;
    out.cost += cauchy(r) - outside;
    ++out.inliers;
  }
  return out;
}

}  // namespace

Refinement refineScan(const LineField& map, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& start,
                      const RefinementConfig& config) {
  config.validate();
  Refinement out;
  out.pose = start;
  if (!start.allFinite()) {
    out.message = "refinement: the start pose is not finite";
    return out;
  }
  const double needed = config.min_inliers * static_cast<double>(points.size());
  if (points.empty()) {
    out.message = "refinement: the scan has no valid return";
    return out;
  }
  Eigen::Vector3d pose = start;
  bool converged = false;
  NormalEquations eq = linearise(map, points, pose, config);
  for (std::size_t it = 0; it < config.max_iterations && !converged; ++it) {
    out.iterations = it + 1;
    if (static_cast<double>(eq.inliers) < needed || eq.inliers < 3) {
      out.message = "refinement: " + std::to_string(eq.inliers) + " of " + std::to_string(points.size()) +
                    " returns lie near a line of the map (fewer than min_inliers)";
      return out;
    }
    // Solve in the eigenbasis, leaving the degenerate directions at zero step.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(eq.h);
    const Eigen::Vector3d values = eig.eigenvalues();
    const double largest = values.maxCoeff();
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    std::size_t degenerate = 0;
    for (int d = 0; d < 3; ++d) {
      if (!(values(d) > config.degeneracy_ratio * largest) || !(values(d) > 0.0)) {
        ++degenerate;
        continue;
      }
      const Eigen::Vector3d v = eig.eigenvectors().col(d);
      step -= v * (v.dot(eq.g) / values(d));
    }
    out.degenerate_directions = degenerate;
    if (!step.allFinite()) {
      out.message = "refinement: the normal equations are singular";
      return out;
    }
    // Halve the step while it raises the cost (the associations change with the pose); where no step down
    // the cost remains, the pose is a minimum.
    bool descended = false;
    for (int halving = 0; halving < 4 && !descended; ++halving, step *= 0.5) {
      Eigen::Vector3d next = pose + step;
      next.z() = wrapAngle(next.z());
      NormalEquations at_next = linearise(map, points, next, config);
      if (at_next.cost <= eq.cost) {
        pose = next;
        eq = at_next;
        descended = true;
      }
    }
    converged = !descended ||
                (step.head<2>().norm() < config.step_tolerance && std::abs(step.z()) < config.step_tolerance / 10.0);
  }
  const double moved = (pose.head<2>() - start.head<2>()).norm();
  const double turned = std::abs(wrapAngle(pose.z() - start.z()));
  if (moved > config.max_correction_translation || turned > config.max_correction_rotation) {
    out.message = "refinement: moved " + std::to_string(moved) + " m, " + std::to_string(turned * 180.0 / M_PI) +
                  " deg from the start (beyond max_correction_*)";
    return out;
  }
  if (!converged) {
    out.message = "refinement: no convergence in " + std::to_string(config.max_iterations) + " iterations";
    return out;
  }
  const double sigma2 = eq.weighted_squares / std::max(eq.weights - 3.0, 1.0);
  Eigen::Matrix3d covariance = sigma2 * eq.h.inverse();
  // Along a degenerate direction the inverse of the nearly singular equations is rounding noise, and can be
  // indefinite (a closure's covariance of -2.7e6 m^2 on the Radish freiburg-campus log). There the
  // covariance is taken in the eigenbasis with the eigenvalue raised to degeneracy_ratio of the largest:
  // positive definite, and as wide as the equations allow.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> final_eig(eq.h);
  const Eigen::Vector3d values = final_eig.eigenvalues();
  const double largest = values.maxCoeff();
  const double floor = std::max(config.degeneracy_ratio, 1e-9) * largest;
  if (largest > 0.0 && !(values.minCoeff() > floor)) {
    const Eigen::Matrix3d& v = final_eig.eigenvectors();
    covariance = sigma2 * v * values.cwiseMax(floor).cwiseInverse().asDiagonal() * v.transpose();
  }
  if (!covariance.allFinite() || !(largest > 0.0)) covariance = Eigen::Matrix3d::Identity();
  out.pose = pose;
  out.covariance = covariance;
  out.converged = true;
  out.inliers = eq.inliers;
  out.rms_distance = std::sqrt(eq.weighted_squares / std::max(eq.weights, 1e-12));
  return out;
}

Refinement refineScan(const LineField& map, const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& start,
                      const Eigen::Vector3d& prior, const RefinementConfig& config) {
  Refinement r = refineScan(map, points, start, config);
  if (!r.converged || r.degenerate_directions == 0) return r;
  Refinement from_prior = refineScan(map, points, prior, config);
  return from_prior.converged ? from_prior : r;
}

}  // namespace polarscan
