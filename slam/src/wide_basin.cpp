#include <polarscan/slam/wide_basin.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <polarscan/common/parameter_range.h>

namespace polarscan {
namespace slam {

void WindowBounds::validate(const char* stage) const {
  if (!(min_translation >= 0.0 && min_translation <= max_translation) || !std::isfinite(max_translation))
    throwOutOfRange(stage, "min_window_translation", min_translation, "0 <= min <= max, finite");
  if (!(min_rotation >= 0.0 && min_rotation <= max_rotation) || !std::isfinite(max_rotation))
    throwOutOfRange(stage, "min_window_rotation", min_rotation, "0 <= min <= max, finite");
}

namespace {
void requirePositiveFinite(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) throwOutOfRange("wide basin", name, value, "> 0");
}
}  // namespace

void WideBasinConfig::validate() const {
  matcher.validate();
  if (keyframes < 1) throwOutOfRange("wide basin", "keyframes", static_cast<double>(keyframes), ">= 1");
  if (!(sigma_count >= 0.0)) throwOutOfRange("wide basin", "sigma_count", sigma_count, ">= 0");
  window.validate("wide basin");
  if (!(agreement_translation >= 0.0))
    throwOutOfRange("wide basin", "agreement_translation", agreement_translation, ">= 0");
  if (!(agreement_rotation >= 0.0)) throwOutOfRange("wide basin", "agreement_rotation", agreement_rotation, ">= 0");
  if (!(vote_margin >= 0.0)) throwOutOfRange("wide basin", "vote_margin", vote_margin, ">= 0");
  if (!(dispute_margin >= 0.0)) throwOutOfRange("wide basin", "dispute_margin", dispute_margin, ">= 0");
  requirePositiveFinite(lost_window_translation, "lost_window_translation");
  requirePositiveFinite(lost_window_rotation, "lost_window_rotation");
  if (!(fallback_min_score >= 0.0 && fallback_min_score <= 1.0))
    throwOutOfRange("wide basin", "fallback_min_score", fallback_min_score, "0 to 1");
  requirePositiveFinite(fallback_sigma_translation, "fallback_sigma_translation");
  requirePositiveFinite(fallback_sigma_rotation, "fallback_sigma_rotation");
}

CorrelativeMatcherConfig WideBasinConfig::defaultMatcher() {
  CorrelativeMatcherConfig m;
  m.depth = 5;
  m.translation_penalty = 0.05;
  m.rotation_penalty = 0.05;
  return m;
}

SearchWindow searchWindow(const Eigen::Matrix3d& covariance, double sigma_count, const WindowBounds& bounds) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance.topLeftCorner<2, 2>());
  const double st = std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
  const double sr = std::sqrt(std::max(0.0, covariance(2, 2)));
  const auto clamp = [](double v, double lo, double hi) { return std::isfinite(v) ? std::clamp(v, lo, hi) : hi; };
  SearchWindow w;
  w.x = w.y = clamp(sigma_count * st, bounds.min_translation, bounds.max_translation);
  w.theta = clamp(sigma_count * sr, bounds.min_rotation, bounds.max_rotation);
  return w;
}

}  // namespace slam
}  // namespace polarscan
