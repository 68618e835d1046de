#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>
#include <polarscan/registration/psm_config.h>
#include <polarscan/registration/psm_covariance.h>
#include <polarscan/registration/psm_orientation_step.h>
#include <polarscan/registration/psm_result.h>
#include <polarscan/registration/psm_translation_step.h>

namespace polarscan {

/** \brief Polar Scan Matching on PolarScans (Diosi & Kleeman 2007; Lee et al. 2013, Section 2).
  *
  * The point-type independent engine behind PolarScanMatching. The reference scan is preprocessed once
  * (setReference) and reused for every match; all buffers are kept between matches, so a match allocates
  * nothing once the scan sizes have been seen.
  *
  * Schedule: iterations alternate between an orientation step (first) and a translation step, each after
  * projecting and resampling the current scan with the latest estimate. The first orientation step
  * searches +-orientation_window beams, later ones +-orientation_refine_window (and the full window again
  * when the narrow minimum lies on its edge). With kSurfaceNormal rows (the default) and without
  * repeat_orientation_search, only the first iteration is an orientation step: the translation step then
  * estimates the rotation jointly. Each translation step re-weights its bearings robustly (C of the
  * weights from the median residual, robust_scale_factor). Stop when the last translation correction |dx| + |dy| is
  * under stop_translation and the last rotation correction under stop_rotation for stop_count iterations
  * in a row, or at max_iterations.
  */
class PolarScanMatcher {
 public:
  /** \brief Called after every iteration with the current estimate (x, y, theta). */
  using IterationCallback = std::function<void(const Eigen::Vector3d& pose)>;

  /** \brief Sets a resolved config (no "preset" zeros). \throws std::invalid_argument when out of range. */
  void setConfig(const PsmConfig& config);
  const PsmConfig& getConfig() const { return config_; }

  /** \brief Stores the reference scan; it is preprocessed on the next match (or config change). */
  void setReference(const PolarScan& reference);
  bool hasReference() const { return has_reference_; }
  /** \brief The preprocessed reference scan (preprocessing it now if needed). */
  const PreprocessedScan& getReference();
  /** \brief How many times the reference was preprocessed (to check the cache). */
  std::size_t getReferencePreprocessCount() const { return reference_preprocess_count_; }

  /** \brief Matches `current` against the reference, starting at `guess` (x, y, theta). Never throws for
    * bad scans: failures come back in the result, with a finite pose.
    */
  PsmResult match(const PolarScan& current, const Eigen::Vector3d& guess,
                  const IterationCallback& callback = IterationCallback());

 private:
  /** \brief The outcome of one run of iterations from a start pose. */
  struct Run {
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
    PsmFailure failure = PsmFailure::kNone;
    std::string message;
    int iterations = 0;
    bool stopped = false;
    /** \brief The run came back to the `basin` pose of iterate() and was ended there. */
    bool returned = false;
    /** \brief The selection (robust weights) of the last translation step. */
    ResidualSelection selection;
    /** \brief The first orientation search found a rival rotation (OrientationStep::has_rival). */
    bool has_rival = false;
    /** \brief That rotation [rad], and its gap and margin in the search's mean error [m]. */
    double rival_rotation = 0.0, rival_gap = 0.0, rival_margin = 0.0;
  };
  /** \brief Iterations from `start`, beginning with the orientation search when `search_orientation`;
    * the run's angle is wrapped to (-pi, pi]. With `basin`, the run ends (returned) as soon as it comes
    * within the stop rule's bounds of that pose: it is falling back into that minimum. */
  Run iterate(const Eigen::Vector3d& start, bool search_orientation, const IterationCallback& callback,
              const Eigen::Vector3d* basin = nullptr);
  /** \brief Lags of the residuals' correlation time: residual_correlation_span in reference beams, at least
    * median_window. */
  std::size_t correlationLags() const;
  /** \brief Evaluates the match at the run's pose. */
  MatchQuality evaluate(const Run& run);
  /** \brief Protection against a neighbouring minimum of repeated structure: reruns from the pose moved
    * +-restart_distance along the least constrained direction and keeps the run with the largest agreement;
    * the covariance then covers the other ends (coverRivalEnds). */
  void restartAlongWeakDirection(Run& run, MatchQuality& quality);
  /** \brief The covariance opens to the ends of the other runs that could as well be the answer: every
    * pose of `ends` outside the 99 % ellipsoid of `pose` that agreementContrast() does not rank below it at
    * 99 % adds (end - pose)(end - pose)^T (a corridor's neighbouring minima along its axis). */
  void coverRivalEnds(const Eigen::Vector3d& pose, const std::vector<Eigen::Vector3d>& ends, MatchQuality& quality);
  /** \brief A rival of the first orientation search within the motion bound: the match is run from the
    * rival rotation too. The better run is kept when agreementContrast() orders the two at 99 %; when it
    * cannot and they end at different poses, the match fails (kAmbiguousOrientation). */
  void settleOrientation(Run& run, const Eigen::Vector3d& guess);
  /** \brief Sum over the usable bearings of s^2 / (dr^2 + s^2), s = robust_scale_floor: how many bearings
    * agree at `pose` (a robust likelihood; larger is better). */
  double agreement(const Eigen::Vector3d& pose);
  /** \brief The terms of agreement() per reference bearing (0 where unusable). */
  void agreementTerms(const Eigen::Vector3d& pose, std::vector<double>& terms);
  /** \brief Paired comparison of two poses on the same reference bearings: z = D / sqrt(tau V) with
    * D = sum_j (a_j - b_j) of their agreement terms and V = sum_j (a_j - b_j)^2, the variance of D were the
    * two equally good and the differences noise, inflated by the noise's correlation time `tau` along the
    * scan (MatchQuality::correlation_time of the match's residuals; not that of the differences, which
    * whole surfaces that fit one pose and not the other correlate). z > 2.576: `a` agrees better at 99 %
    * (two-sided); 0 when V = 0. */
  double agreementContrast(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tau);
  void prepareReference();
  void projectAndResample(const Eigen::Vector3d& pose);
  ResidualSelection selection() const;
  /** \brief `select` with C = min(C, max(floor, k sigma)^2), sigma the robust scale of the current
    * residuals (robust_scale_factor k, robust_scale_floor); `select` itself when k = 0. */
  ResidualSelection robustSelection(const ResidualSelection& select);

  PsmConfig config_;
  bool has_reference_ = false;
  bool reference_ready_ = false;
  std::size_t reference_preprocess_count_ = 0;
  PolarScan reference_raw_;
  PreprocessedScan reference_;
  BeamTable reference_beams_;
  MaskedRanges reference_masked_;
  std::vector<Eigen::Vector2f> reference_normals_;
  TranslationRows translation_rows_;

  PreprocessedScan current_;
  BeamTable current_beams_;
  ProjectedScan projected_;
  ResampledScan resampled_;
  /** \brief resampled_ holds the current scan at resampled_pose_ (reset by every match). */
  bool resampled_valid_ = false;
  Eigen::Vector3d resampled_pose_ = Eigen::Vector3d::Zero();
  MaskedRanges current_masked_;
  OrientationScratch orientation_scratch_;
  std::vector<float> residual_scratch_;
  std::vector<double> terms_a_, terms_b_;
};

}  // namespace polarscan
