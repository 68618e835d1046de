#include <polarscan/evaluation/metrics.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <Eigen/Cholesky>

namespace polarscan {
namespace evaluation {

namespace {

double mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double sampleStd(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double m = mean(values);
  double sum = 0.0;
  for (double v : values) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

}  // namespace

PoseError poseError(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth) {
  return {(estimate.head<2>() - truth.head<2>()).norm(), std::abs(wrapAngle(estimate.z() - truth.z()))};
}

std::string SuccessThreshold::label() const {
  std::ostringstream out;
  out << std::setprecision(3) << translation * 100.0 << "cm/" << rotation * 180.0 / M_PI << "deg";
  return out.str();
}

std::vector<SuccessThreshold> defaultThresholds() {
  return {{0.05, 1.0 * M_PI / 180.0}, {0.10, 2.0 * M_PI / 180.0}};
}

bool PairResult::succeeded(const SuccessThreshold& threshold) const {
  if (!outcome.converged) return false;
  const PoseError e = matchError();
  return e.translation <= threshold.translation && e.rotation <= threshold.rotation;
}

double PairResult::mahalanobisSquared() const {
  const Eigen::Matrix3d& c = outcome.covariance;
  if (!c.allFinite()) return std::nan("");
  const Eigen::LLT<Eigen::Matrix3d> llt(c);
  if (llt.info() != Eigen::Success) return std::nan("");
  Eigen::Vector3d e = outcome.pose - truth;
  e.z() = wrapAngle(e.z());
  return e.dot(llt.solve(e));
}

PairResult guessOnlyResult(const std::string& id, const std::string& family, const Eigen::Vector3d& guess,
                           const Eigen::Vector3d& truth, const std::string& name) {
  PairResult r;
  r.id = id;
  r.family = family;
  r.method = name;
  r.truth = truth;
  r.guess = guess;
  r.outcome.pose = guess;
  r.outcome.converged = true;
  return r;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

Summary summarize(const std::vector<PairResult>& results, const std::vector<SuccessThreshold>& thresholds) {
  Summary s;
  s.thresholds = thresholds;
  s.success_rate.assign(thresholds.size(), 0.0);
  if (results.empty()) return s;
  s.method = results.front().method;
  s.family = results.front().family;
  s.pairs = results.size();
  std::vector<double> translation, rotation, match_us, restore_us, nees;
  std::vector<std::size_t> successes(thresholds.size(), 0);
  for (const auto& r : results) {
    if (r.family != s.family) s.family.clear();
    if (r.outcome.converged) {
      ++s.converged;
      if (!thresholds.empty() && !r.succeeded(thresholds.front())) ++s.converged_wrong;
      const double d2 = r.mahalanobisSquared();
      if (std::isfinite(d2)) {
        nees.push_back(d2);
        s.outside_99 += d2 > kChiSquare3Dof99;
      }
    }
    for (std::size_t k = 0; k < thresholds.size(); ++k)
      if (r.succeeded(thresholds[k])) ++successes[k];
    const PoseError e = r.effectiveError();
    translation.push_back(e.translation);
    rotation.push_back(e.rotation);
    match_us.push_back(r.outcome.match_us);
    restore_us.push_back(r.outcome.restore_us);
  }
  for (std::size_t k = 0; k < thresholds.size(); ++k)
    s.success_rate[k] = static_cast<double>(successes[k]) / static_cast<double>(s.pairs);
  s.median_translation = median(translation);
  s.mean_translation = mean(translation);
  s.std_translation = sampleStd(translation);
  s.median_rotation = median(rotation);
  s.mean_rotation = mean(rotation);
  s.std_rotation = sampleStd(rotation);
  s.median_match_us = median(match_us);
  s.median_restore_us = median(restore_us);
  s.with_covariance = nees.size();
  s.mean_nees = nees.empty() ? std::nan("") : mean(nees);
  return s;
}

std::vector<Summary> summarizeByMethod(const std::vector<PairResult>& results, bool per_family,
                                       const std::vector<SuccessThreshold>& thresholds) {
  std::vector<std::string> methods, families;
  for (const auto& r : results) {
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    if (std::find(families.begin(), families.end(), r.family) == families.end()) families.push_back(r.family);
  }
  std::sort(families.begin(), families.end());
  std::vector<Summary> summaries;
  for (const auto& method : methods) {
    std::vector<PairResult> of_method;
    for (const auto& r : results)
      if (r.method == method) of_method.push_back(r);
    summaries.push_back(summarize(of_method, thresholds));
    summaries.back().family.clear();
    if (!per_family || families.size() < 2) continue;
    for (const auto& family : families) {
      std::vector<PairResult> of_family;
      for (const auto& r : of_method)
        if (r.family == family) of_family.push_back(r);
      if (!of_family.empty()) summaries.push_back(summarize(of_family, thresholds));
    }
  }
  return summaries;
}

}  // namespace evaluation
}  // namespace polarscan
