#pragma once

#include <cstddef>
#include <deque>

#include <Eigen/Core>

namespace polarscan {
namespace slam {

/** \brief Parameters of the online scale of a motion prior's noise model (issue 17). */
struct NoiseScaleConfig {
  /** \brief Scale the model by what the matches say; default true (false: the model as configured). */
  bool enabled = true;
  /** \brief The scale is the median over the last `window` samples [samples]; default 100; range >= 1. */
  std::size_t window = 100;
  /** \brief Fewer samples than this leave the scale at 1 [samples]; default 10; range [1, window]. */
  std::size_t min_samples = 10;
  /** \brief Bounds of the scale of the standard deviations [-]; defaults 0.1 and 10; range
    * 0 < min <= 1 <= max. */
  double min_scale = 0.1;
  double max_scale = 10.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief How wrong a motion prior (the wheel odometry, constant velocity) really is, measured against the
  * converged matches: a factor for its translation and one for its rotation standard deviation.
  *
  * A noise model fixed in advance fits no log: the Radish csail odometry turns up to 30 deg wrong in a
  * keyframe step, infinite-corridor's is more precise in rotation than the matches. The prior's error against
  * a match has the variance s^2 v + m (model variance v, match variance m: independent errors add), so over
  * the last `window` samples s^2 = median(e^2 / v) / c - median(m / v), c the median of a chi^2 of the
  * sample's degrees of freedom (2 for the translation, 1 for the rotation). The median keeps wrong matches
  * from moving it much: 20 % of them raise it by a fifth to a third. */
class NoiseScale {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit NoiseScale(const NoiseScaleConfig& config = NoiseScaleConfig());
  /** \brief One sample: the prior's motion minus the match's [m, m, rad], the model covariance of the prior
    * (unscaled) and the match's covariance [m^2, rad^2]. Samples with a model variance that is not positive
    * are ignored. */
  void add(const Eigen::Vector3d& error, const Eigen::Matrix3d& model, const Eigen::Matrix3d& match);
  /** \brief The factor of the translation standard deviation; 1 until min_samples. */
  double translation() const { return translation_; }
  /** \brief The factor of the rotation standard deviation; 1 until min_samples. */
  double rotation() const { return rotation_; }
  /** \brief `model` with its standard deviations scaled (S model S, S = diag(t, t, r)). */
  Eigen::Matrix3d scaled(const Eigen::Matrix3d& model) const;
  /** \brief Samples in the window. */
  std::size_t samples() const { return translation_ratios_.error.size(); }

 private:
  /** \brief One component's e^2 / v and m / v. */
  struct Ratios {
    std::deque<double> error, match;
    void push(double e, double m, std::size_t window);
  };
  double scaleOf(const Ratios& ratios, double chi2_median) const;

  NoiseScaleConfig config_;
  Ratios translation_ratios_;
  Ratios rotation_ratios_;
  double translation_ = 1.0;
  double rotation_ = 1.0;
};

}  // namespace slam
}  // namespace polarscan
