#include <polarscan/slam/noise_scale.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace polarscan {
namespace slam {

namespace {
// Medians of chi^2 with 2 and 1 degrees of freedom (2 ln 2; the inverse CDF at 0.5).
constexpr double kChi2Median2 = 1.3862943611198906;
constexpr double kChi2Median1 = 0.45493642311957283;
}  // namespace

void NoiseScaleConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("noise scale " + what); };
  if (window < 1) fail("window = 0 must be >= 1");
  if (min_samples < 1 || min_samples > window)
    fail("min_samples = " + std::to_string(min_samples) + " must be in [1, window = " + std::to_string(window) + "]");
  if (!(min_scale > 0.0 && min_scale <= 1.0))
    fail("min_scale = " + std::to_string(min_scale) + " must be in (0, 1]");
  if (!(max_scale >= 1.0) || !std::isfinite(max_scale))
    fail("max_scale = " + std::to_string(max_scale) + " must be >= 1 and finite");
}

NoiseScale::NoiseScale(const NoiseScaleConfig& config) : config_((config.validate(), config)) {}

namespace {
double median(const std::deque<double>& values) {
  std::vector<double> v(values.begin(), values.end());
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

void NoiseScale::Ratios::push(double e, double m, std::size_t window) {
  error.push_back(e);
  match.push_back(m);
  if (error.size() > window) {
    error.pop_front();
    match.pop_front();
  }
}

double NoiseScale::scaleOf(const Ratios& ratios, double chi2_median) const {
  const double s2 = median(ratios.error) / chi2_median - median(ratios.match);
  return std::clamp(std::sqrt(std::max(s2, 0.0)), config_.min_scale, config_.max_scale);
}

void NoiseScale::add(const Eigen::Vector3d& error, const Eigen::Matrix3d& model, const Eigen::Matrix3d& match) {
  const double vt = model(0, 0), vr = model(2, 2);
  if (!config_.enabled || !(vt > 0.0) || !(vr > 0.0) || !error.allFinite() || !match.allFinite()) return;
  translation_ratios_.push(error.head<2>().squaredNorm() / vt, 0.5 * (match(0, 0) + match(1, 1)) / vt, config_.window);
  rotation_ratios_.push(error.z() * error.z() / vr, match(2, 2) / vr, config_.window);
  if (samples() < config_.min_samples) return;
  translation_ = scaleOf(translation_ratios_, kChi2Median2);
  rotation_ = scaleOf(rotation_ratios_, kChi2Median1);
}

Eigen::Matrix3d NoiseScale::scaled(const Eigen::Matrix3d& model) const {
  const Eigen::DiagonalMatrix<double, 3> s(translation_, translation_, rotation_);
  return s * model * s;
}

}  // namespace slam
}  // namespace polarscan
