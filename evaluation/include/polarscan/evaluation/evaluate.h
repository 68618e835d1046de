#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/evaluation/method_runner.h>
#include <polarscan/evaluation/metrics.h>

namespace polarscan {
namespace evaluation {

/** \brief One scan pair of an evaluation set, with its guess and its true relative pose. */
struct EvalPair {
  std::string id;      ///< unique within the set
  std::string family;  ///< group for per-family summaries; "" when the set has none
  ScanCloud::ConstPtr reference;  ///< scan in the reference frame (one point per beam, NaN kept)
  ScanCloud::ConstPtr current;    ///< scan whose pose in the reference frame is sought
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();  ///< where the matcher starts (x [m], y [m], theta [rad])
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();  ///< true pose of current in reference
};

/** \brief Called after each match with (matches done, matches in total). */
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/** \brief What evaluateMethods runs. */
struct EvaluationOptions {
  MatcherConfig matcher;
  /** \brief Also emit a guess-only row named `guess_name` per pair (the floor); default false. */
  bool include_guess_row = false;
  /** \brief Name of the guess-only row; default "odometry". */
  std::string guess_name = "odometry";
  /** \brief Progress callback; may be empty. */
  ProgressCallback progress;
};

/** \brief Runs every method on every pair (pairs outermost, methods in the given order).
  * \throws MethodError when a method needs a component this build lacks (before any match runs). */
std::vector<PairResult> evaluateMethods(const std::vector<EvalPair>& pairs, const std::vector<Method>& methods,
                                        const EvaluationOptions& options = EvaluationOptions());

}  // namespace evaluation
}  // namespace polarscan
