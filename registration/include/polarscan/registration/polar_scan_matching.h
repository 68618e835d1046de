#pragma once

#include <optional>
#include <string>

#include <pcl/registration/registration.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/registration/polar_scan_matcher.h>
#include <polarscan/registration/psm_config.h>
#include <polarscan/registration/psm_result.h>
#include <polarscan/registration/scan_cloud_reader.h>

namespace polarscan {

/** \brief Polar Scan Matching (Diosi & Kleeman 2007) as a pcl::Registration, for 2D laser scans.
  *
  * Source = the current scan, target = the reference scan. getFinalTransformation() maps source points
  * into the target frame: it is the pose of the current sensor in the reference frame,
  * p_ref = R(theta) p_cur + t, a rotation about z plus (x, y, 0); the guess of align() is read the same way
  * (its z, roll and pitch are ignored). Clouds follow the scan model of common/scan_cloud.h (x, y in the
  * sensor frame, one point per beam in bearing order, NaN for no return; or invalid beams dropped). The
  * grids are inferred from the clouds unless set with setScanGeometry(); the current scan is resampled onto
  * the target's bearings, so the two may differ. setIndices() is not supported: PSM uses every beam.
  *
  * Failures never throw out of align(): a cloud off the scan model or a parameter out of range gives
  * kInvalidInput with the message; every failure leaves hasConverged() false, getFailureReason() and
  * getFailureMessage() set, and a finite final transformation (the last finite estimate, or the guess).
  *
  * Parameters marked "preset" default to 0, meaning: the value of the sensor preset (setSensorPreset), or
  * when none is set, of the preset that fits the target's grid (presetModelForGeometry: LMS200 181 beams /
  * 180 deg, 361 / 180 deg, URG-04LX 682 / 240 deg, UTM-30LX 1081 / 270 deg), or for any other grid the
  * LMS200 preset scaled to its beam spacing.
  *
  * Defaults versus the reference implementation: the translation step uses the exact Jacobian that Eq. (4)
  * approximates, in perpendicular distance and jointly with the rotation (PsmTranslationJacobian::
  * kSurfaceNormal); the orientation step then searches whole beams. setTranslationJacobian(kBearing)
  * with setOrientationRefinement(kParabola) gives the reference's Eq. (4) rows and parabolic refinement
  * (slower along corridors, biased by a few tenths of a degree; see the tests).
  *
  * The target's preprocessing (filter, segments, surface normals) is cached until setInputTarget(),
  * setTargetScanGeometry() or a preprocessing parameter changes. The base class's target search tree is a
  * FiniteTargetSearch that is never built by align(); pcl::Registration::getFitnessScore() (not virtual:
  * the mean squared nearest-neighbour distance, as for ICP) builds it on first use and skips NaN points.
  *
  * Errors follow PCL's registrations: align() never throws; a failure is hasConverged() == false with
  * getFailureReason() / getFailureMessage() (docs/reliability.md).
  *
  * Thread safety: as PCL's registrations, one matcher per thread (align() mutates the matcher). Matchers in
  * different threads may share input clouds, the target included: they are only read
  * (test/robust/test_concurrent_matching.cpp, run under ThreadSanitizer).
  */
template <typename PointSource, typename PointTarget>
class PolarScanMatching : public pcl::Registration<PointSource, PointTarget, float> {
 public:
  using Base = pcl::Registration<PointSource, PointTarget, float>;
  using PointCloudSource = typename Base::PointCloudSource;
  using PointCloudTarget = typename Base::PointCloudTarget;
  using PointCloudTargetConstPtr = typename Base::PointCloudTargetConstPtr;
  using Matrix4 = typename Base::Matrix4;
  using Ptr = pcl::shared_ptr<PolarScanMatching<PointSource, PointTarget>>;
  using ConstPtr = pcl::shared_ptr<const PolarScanMatching<PointSource, PointTarget>>;

  PolarScanMatching();
  ~PolarScanMatching() override = default;

  /** \brief Sets the reference scan; its preprocessing is redone on the next align(). An empty or null
    * cloud unsets it (PCL would keep the previous one): align() then does nothing (PCL_ERROR) and
    * hasConverged() is false with the reason in getFailureMessage(). */
  void setInputTarget(const PointCloudTargetConstPtr& cloud) override;
  /** \brief Sets the current scan; an empty or null one is reported as for setInputTarget(). */
  void setInputSource(const typename Base::PointCloudSourceConstPtr& cloud) override;

  /** \name Scan geometry (beam_count 0 = infer from the cloud, the default) */
  ///@{
  /** \brief The grid of both scans. */
  void setScanGeometry(const ScanGeometry& geometry);
  void setSourceScanGeometry(const ScanGeometry& geometry) { source_geometry_ = geometry; }
  void setTargetScanGeometry(const ScanGeometry& geometry);
  /** \brief The explicit source grid, or the one read from the last source (beam_count 0 before). */
  ScanGeometry getSourceScanGeometry() const { return source_scan_.geometry; }
  /** \brief The explicit target grid, or the one read from the target (beam_count 0 before). */
  ScanGeometry getTargetScanGeometry() const { return target_scan_.geometry; }
  ///@}

  /** \name Configuration */
  ///@{
  /** \brief All parameters at once (max_iterations goes to setMaximumIterations). */
  void setConfig(const PsmConfig& config);
  /** \brief All parameters as set ("preset" fields 0 unless set). */
  PsmConfig getConfig() const;
  /** \brief The parameters used by the last align(), preset fields filled in. */
  const PsmConfig& getResolvedConfig() const { return matcher_.getConfig(); }
  /** \brief Takes the sensor-dependent defaults from `model` (explicitly set values still win). */
  void setSensorPreset(SensorModel model) { sensor_preset_ = model; }
  /** \brief Back to picking the preset from the target's grid (the default). */
  void clearSensorPreset() { sensor_preset_.reset(); }
  std::optional<SensorModel> getSensorPreset() const { return sensor_preset_; }
  ///@}

  /** \name Preprocessing parameters (see PsmPreprocessingConfig for units, defaults and ranges) */
  ///@{
  /** \brief Median filter width [beams]; default 5; odd, 1 to 15. */
  void setMedianWindow(int beams) { config_.preprocessing.median_window = beams; }
  int getMedianWindow() const { return config_.preprocessing.median_window; }
  /** \brief Minimum usable range [m]; default 0.1; [0, max range). */
  void setMinRange(double metres) { config_.preprocessing.range_min = metres; }
  double getMinRange() const { return config_.preprocessing.range_min; }
  /** \brief Maximum usable range [m]; default 0 = preset: no cap beyond the data (see
    * setReferenceRangeCap); > min range, +infinity allowed. */
  void setMaxRange(double metres) { config_.preprocessing.range_max = metres; }
  double getMaxRange() const { return config_.preprocessing.range_max; }
  /** \brief Preset range cap of the reference implementation (10 m LMS200, 5.3 m URG-04LX, 7 m UTM-30LX)
    * instead of none; default false. */
  void setReferenceRangeCap(bool reference) { config_.preprocessing.reference_range_cap = reference; }
  bool getReferenceRangeCap() const { return config_.preprocessing.reference_range_cap; }
  /** \brief Segment break distance [m]; default 0.2; > 0. */
  void setSegmentMaxDistance(double metres) { config_.preprocessing.segment_max_distance = metres; }
  double getSegmentMaxDistance() const { return config_.preprocessing.segment_max_distance; }
  ///@}

  /** \name Matching parameters (see PsmMatchingConfig for units, defaults and ranges) */
  ///@{
  /** \brief Largest range difference a translation step uses [m]; default 1.0; > 0. */
  void setMaxError(double metres) { config_.matching.max_error = metres; }
  double getMaxError() const { return config_.matching.max_error; }
  /** \brief C of the weights C / (dr^2 + C) [m^2]; default 0.49; > 0. */
  void setWeightingFactor(double square_metres) { config_.matching.weighting_factor = square_metres; }
  double getWeightingFactor() const { return config_.matching.weighting_factor; }
  /** \brief Fewest bearings a step may use; default 0 = preset (40 / 200 / 300); >= 3. */
  void setMinValidPoints(std::size_t beams) { config_.matching.min_valid_points = beams; }
  std::size_t getMinValidPoints() const { return config_.matching.min_valid_points; }
  /** \brief First orientation search half-width W [beams]; default 0 = preset (20 / 80 / 200); >= 1. */
  void setOrientationWindow(int beams) { config_.matching.orientation_window = beams; }
  int getOrientationWindow() const { return config_.matching.orientation_window; }
  /** \brief Later orientation search half-width [beams]; default 0 = preset (5 deg of beams); 1 to W. */
  void setOrientationRefineWindow(int beams) { config_.matching.orientation_refine_window = beams; }
  int getOrientationRefineWindow() const { return config_.matching.orientation_refine_window; }
  /** \brief Rows of the translation step; default kSurfaceNormal (kBearing = the reference's Eq. (4)). */
  void setTranslationJacobian(PsmTranslationJacobian jacobian) { config_.matching.translation_jacobian = jacobian; }
  PsmTranslationJacobian getTranslationJacobian() const { return config_.matching.translation_jacobian; }
  /** \brief Sub-beam orientation refinement; default kLeastSquares (kParabola = the reference's). */
  void setOrientationRefinement(PsmOrientationRefinement refinement) {
    config_.matching.orientation_refinement = refinement;
  }
  PsmOrientationRefinement getOrientationRefinement() const { return config_.matching.orientation_refinement; }
  /** \brief Stop rule translation bound |dx| + |dy| [m]; default 0.004; > 0. */
  void setStopTranslation(double metres) { config_.matching.stop_translation = metres; }
  double getStopTranslation() const { return config_.matching.stop_translation; }
  /** \brief Stop rule rotation bound |dtheta| [rad]; default 0.0005; > 0. */
  void setStopRotation(double radians) { config_.matching.stop_rotation = radians; }
  double getStopRotation() const { return config_.matching.stop_rotation; }
  /** \brief Consecutive iterations the stop rule must hold; default 3; >= 1. */
  void setStopCount(int iterations) { config_.matching.stop_count = iterations; }
  int getStopCount() const { return config_.matching.stop_count; }
  /** \brief Eigenvalue ratio under which the translation is singular; default 0.01; [0, 1). */
  void setSingularRatio(double ratio) { config_.matching.singular_ratio = ratio; }
  double getSingularRatio() const { return config_.matching.singular_ratio; }
  /** \brief Motion prior: farthest a match may end from its guess [m], [rad]; default +infinity (none);
    * > 0. Beyond it the match fails (kOutsideMotionBound) and the guess stands. */
  void setMotionBound(double metres, double radians) {
    config_.matching.max_motion_translation = metres;
    config_.matching.max_motion_rotation = radians;
  }
  double getMotionBoundTranslation() const { return config_.matching.max_motion_translation; }
  double getMotionBoundRotation() const { return config_.matching.max_motion_rotation; }
  /** \brief Whether reaching the iteration limit is a failure (kMaxIterations); default false. */
  void setFailureAfterMaxIterations(bool fail) { config_.matching.failure_after_max_iterations = fail; }
  bool getFailureAfterMaxIterations() const { return config_.matching.failure_after_max_iterations; }
  /** \brief Lower bound of the covariance's residual standard deviation [m]; default 0.01; >= 0. */
  void setResidualSigmaFloor(double metres) { config_.matching.residual_sigma_floor = metres; }
  double getResidualSigmaFloor() const { return config_.matching.residual_sigma_floor; }
  /** \brief Span of the neighbours a reference normal is fitted to [m]; default 0.5; > 0. */
  void setNormalSpan(double metres) { config_.matching.normal_span = metres; }
  double getNormalSpan() const { return config_.matching.normal_span; }
  ///@}

  /** \name Outcome of the last align() */
  ///@{
  PsmFailure getFailureReason() const { return result_.failure; }
  /** \brief Human-readable reason of the failure; empty after a converged match. */
  const std::string& getFailureMessage() const { return result_.message; }
  /** \brief Covariance of (x, y, theta) [m^2, rad^2] from the final residuals (see evaluateMatch()). */
  const Eigen::Matrix3d& getCovariance() const { return result_.covariance; }
  /** \brief Mean |r_ref - r_cur| of the final match over the usable bearings [m]; NaN when none. */
  double getMeanResidual() const { return result_.mean_residual; }
  /** \brief Everything above plus the pose in (x, y, theta) form. */
  const PsmResult& getResult() const { return result_; }
  /** \brief How often the target was preprocessed (it is cached between aligns). */
  std::size_t getTargetPreprocessCount() const { return matcher_.getReferencePreprocessCount(); }
  ///@}

 protected:
  void computeTransformation(PointCloudSource& output, const Matrix4& guess) override;

  using Base::converged_;
  using Base::final_transformation_;
  using Base::input_;
  using Base::max_iterations_;
  using Base::nr_iterations_;
  using Base::previous_transformation_;
  using Base::reg_name_;
  using Base::target_;
  using Base::transformation_;
  using Base::tree_;
  using Base::update_visualizer_;

 private:
  /** \brief Reads the target (when changed) and the source and resolves the config; throws on bad input. */
  void prepareScans();
  /** \brief Writes the result into the pcl::Registration state and transforms `output`. */
  void publish(PointCloudSource& output);
  /** \brief A failed state for an input PCL rejects before computeTransformation() could report it. */
  void rejectInput(const std::string& what);

  PsmConfig config_;
  std::optional<SensorModel> sensor_preset_;
  ScanGeometry source_geometry_;
  ScanGeometry target_geometry_;
  bool target_changed_ = true;
  ScanCloudReader<PointSource> source_reader_;
  ScanCloudReader<PointTarget> target_reader_;
  PolarScan source_scan_;
  PolarScan target_scan_;
  PolarScanMatcher matcher_;
  PsmResult result_;
  PointCloudSource visualized_;

 public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace polarscan

#ifdef PCL_NO_PRECOMPILE
#include <polarscan/registration/impl/polar_scan_matching.hpp>
#endif
