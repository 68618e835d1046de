#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/angle.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/registration/psm_covariance.h>

namespace polarscan {
namespace evaluation {

/** \brief How far an estimated relative pose is from the true one. */
struct PoseError {
  /** \brief |t_est - t_true| [m]: the translation of est (-) true, as in Kümmerle et al. (2009). */
  double translation = 0.0;
  /** \brief |wrap(theta_est - theta_true)| [rad], in [0, pi]. */
  double rotation = 0.0;
};

/** \brief The error of `estimate` against `truth`, both (x [m], y [m], theta [rad]). */
PoseError poseError(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth);

/** \brief A success threshold: a converged match whose errors are both within the bounds. */
struct SuccessThreshold {
  double translation = 0.05;  ///< [m]; default 5 cm, range >= 0
  double rotation = 0.0174532925199432958;  ///< [rad]; default 1 deg, range >= 0
  /** \brief "5cm/1deg"-style label. */
  std::string label() const;
};

/** \brief The two thresholds the evaluation reports: 5 cm / 1 deg and 10 cm / 2 deg. */
std::vector<SuccessThreshold> defaultThresholds();

/** \brief One method run on one scan pair. */
struct PairResult {
  std::string id;      ///< pair id (simulator id, relation "t1-t2", keyframe index, bag scan index)
  std::string family;  ///< the pair's group for per-family summaries ("" when none)
  std::string method;  ///< method string (toString(Method)) or "odometry" for the guess-only row
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();  ///< true pose of current in reference [m, m, rad]
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();  ///< the guess the matcher started from
  MatchOutcome outcome;

  /** \brief The pose a user gets: the match when it converged, the guess otherwise (Kümmerle's fallback). */
  Eigen::Vector3d effectivePose() const { return outcome.converged ? outcome.pose : guess; }
  /** \brief Error of the matcher's own pose (outcome.pose), as written to the per-pair file. */
  PoseError matchError() const { return poseError(outcome.pose, truth); }
  /** \brief Error of effectivePose(): what the summaries average. */
  PoseError effectiveError() const { return poseError(effectivePose(), truth); }
  /** \brief Converged and matchError() within `threshold`. */
  bool succeeded(const SuccessThreshold& threshold) const;
  /** \brief Squared Mahalanobis distance e^T Sigma^-1 e of the matcher's own error e = (x, y, wrapped theta)
    * of outcome.pose minus truth under outcome.covariance [dimensionless; chi-square with 3 dof when the
    * covariance holds the error]; NaN when the covariance is not finite or not positive definite. */
  double mahalanobisSquared() const;
};


/** \brief The guess-only result: pose = guess, converged, no time. The floor every matcher must beat. */
PairResult guessOnlyResult(const std::string& id, const std::string& family, const Eigen::Vector3d& guess,
                           const Eigen::Vector3d& truth, const std::string& name = "odometry");

/** \brief Statistics of one method over a set of pairs. Errors are of effectivePose() (a failed match
  * falls back to its guess and counts as failed); times are over all pairs. */
struct Summary {
  std::string method;
  std::string family;          ///< "" for all families together
  std::size_t pairs = 0;
  std::size_t converged = 0;
  std::vector<SuccessThreshold> thresholds;
  std::vector<double> success_rate;  ///< per threshold, in [0, 1]
  double median_translation = 0.0;   ///< [m]
  double mean_translation = 0.0;     ///< [m]
  double std_translation = 0.0;      ///< sample standard deviation [m]
  double median_rotation = 0.0;      ///< [rad]
  double mean_rotation = 0.0;        ///< [rad]
  double std_rotation = 0.0;         ///< [rad]
  double median_match_us = 0.0;
  double median_restore_us = 0.0;
  /** \brief Converged matches whose error exceeds the first threshold (5 cm / 1 deg): wrong answers the
    * matcher did not flag. */
  std::size_t converged_wrong = 0;
  /** \brief Converged matches with a covariance (PSM, the robust pipeline), over which the next two run. */
  std::size_t with_covariance = 0;
  /** \brief Mean squared Mahalanobis distance of their errors, the NEES (3 when consistent); NaN for none. */
  double mean_nees = 0.0;
  /** \brief Of them, those outside their own 99 % ellipsoid (squared distance > polarscan::kChiSquare3Dof99). */
  std::size_t outside_99 = 0;
};

/** \brief Summarises `results` (all of one method) under `thresholds`; an empty set gives zeros. */
Summary summarize(const std::vector<PairResult>& results,
                  const std::vector<SuccessThreshold>& thresholds = defaultThresholds());

/** \brief One Summary per method (in first-appearance order) over all families, and when `per_family`
  * one more per (method, family) after each method's overall row. */
std::vector<Summary> summarizeByMethod(const std::vector<PairResult>& results, bool per_family,
                                       const std::vector<SuccessThreshold>& thresholds = defaultThresholds());

/** \brief Median of a set of values (mean of the middle two for an even count); 0 for none. */
double median(std::vector<double> values);

}  // namespace evaluation
}  // namespace polarscan
