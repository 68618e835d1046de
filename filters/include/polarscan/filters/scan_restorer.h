#pragma once

#include <polarscan/filters/restoration_diagnostics.h>

namespace polarscan {

/** \brief All parameters of the scan restoration (Section 3), with the paper's defaults. */
struct RestorationParameters {
  /** \brief Section 3.1. */
  SegmentationParameters segmentation;
  /** \brief Threshold U of Eq. (10) [m]: how much longer than its chord a chain of points may be and
    * still count as straight; default 0.01 (the range noise sigma of Figure 2; the paper gives no value);
    * range > 0. Larger values smooth g over range noise but let chains run round corners, spreading a
    * turn over several gradients (at 0.02 m a 40 deg door hinge seen at 6 m with 1 deg beams shows as
    * three gradients of 8-16 deg and escapes p = 30 deg). */
  double length_tolerance = 0.01;
  /** \brief Section 3.3. */
  TargetParameters targets;
  /** \brief Largest closure error of a curvature chain before it is replaced by the Cartesian
    * interpolation [fraction of d, Eq. (16)]; default 0.5; range > 0 (infinity: never). See RunContext. */
  double max_chain_closure = 0.5;
  /** \brief Section 3.4; default kLinear (the method of the paper's Figure 14). */
  Interpolation interpolation = Interpolation::kLinear;
  /** \brief Re-express restored points on the scan's own bearings; default true (see ScanRestorer). */
  bool resample_to_bearing_grid = true;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate(double angle_increment) const;
};

/** \brief The scan restoration of Lee, Lee & Lee (2013) on one polar scan: segmentation, curvature
  * function, restoration targets, interpolation. Non-template core of ScanRestoration; it keeps its
  * buffers between calls, so restoring scans of a constant size allocates nothing after the first.
  *
  * Restored points lie on the restored surface but not on the original bearings. With
  * resample_to_bearing_grid each restored beam instead takes the nearest crossing of its bearing with
  * the restored polyline (anchor is-1, restored points, anchor ie+1), falling back to the chord between
  * the anchors; a beam that crosses neither keeps its original point. PSM needs this: it reads both
  * scans as ranges on a regular bearing grid (one range per bearing), so an off-grid point would be
  * rejected by toPolarScan or snapped to a wrong bearing.
  */
class ScanRestorer {
 public:
  explicit ScanRestorer(const RestorationParameters& parameters = RestorationParameters());

  /** \brief Sets the parameters (validated at the next restore()). */
  void setParameters(const RestorationParameters& parameters) { parameters_ = parameters; }
  const RestorationParameters& getParameters() const { return parameters_; }
  /** \brief Mutable parameters (validated at the next restore()). */
  RestorationParameters& parameters() { return parameters_; }

  /** \brief Restores `scan`; returns one point per beam [m, sensor frame], NaN for no return. Beams
    * without return stay without return; scans with fewer than 3 returns are passed through.
    * \throws std::invalid_argument for parameters out of range, ScanModelError for a malformed scan. */
  const ScanPoints& restore(const PolarScan& scan);

  /** \brief Restores the given `targets` of `scan` (bearing order, not overlapping, within the scan)
    * instead of those of Eqs. (13)-(14): segmentation, curvature function and interpolation as restore().
    * \throws as restore(), and std::invalid_argument for targets off the scan or out of order. */
  const ScanPoints& restore(const PolarScan& scan, const std::vector<RestorationTarget>& targets);

  /** \brief As restore(scan, targets), with the scan's segmentation already made by the caller with this
    * restorer's getParameters().segmentation (MovedReturnDetector::getSegmentation() where the two agree),
    * so that it is not made twice.
    * \throws as restore(scan, targets), and std::invalid_argument where `segmentation` does not have one
    * index per beam, a segment lies off the scan or out of order, or an index names no segment. */
  const ScanPoints& restore(const PolarScan& scan, const std::vector<RestorationTarget>& targets,
                            const ScanSegmentation& segmentation);

  /** \brief Records that a scan was passed through without restore(): empty diagnostics with `note`. */
  void passThrough(const std::string& note);

  /** \brief Diagnostics of the last restore() or passThrough(). */
  const RestorationDiagnostics& getDiagnostics() const { return diagnostics_; }

 private:
  /** Validates, converts the scan to points and segments it (or takes `segmentation`; the curvature
    * function is the caller's); false when it is passed through (< 3 returns). */
  bool prepare(const PolarScan& scan, const ScanSegmentation* segmentation = nullptr);
  const ScanPoints& restoreGiven(const PolarScan& scan, const std::vector<RestorationTarget>& targets,
                                 const ScanSegmentation* segmentation);
  /** Marks diagnostics_.targets and restores their runs. */
  void restoreTargets(std::size_t beam_count);
  void markTargets(std::size_t beam_count);
  /** Restores every run with two anchors; a run of several targets that fails the occlusion test is
    * replaced in the diagnostics by its targets, each restored (or rejected) on its own. */
  void restoreRuns();
  /** kRestored when beams first-1 and last+1 are returns, else which neighbour is missing. */
  RunOutcome anchorOutcome(const RestorationRun& run) const;
  /** Interpolation (restoreRun) and finishRun. */
  void restoreAndFinish(RestorationRun& run);
  /** Appends the targets inside `run` to split_runs_, each restored on its own; false (nothing done)
    * when `run` holds a single target. */
  bool splitIntoTargets(const RestorationRun& run);
  /** The occlusion test of a restored run: when its surface passes in front of one of its measured
    * points, the Cartesian chord instead, and when that does too, the run is left unchanged
    * (kNotOccluding); otherwise the run is resampled onto its bearings. */
  void finishRun(RestorationRun& run);
  /** crossings_ := the range at which each beam of `run` crosses the restored polyline (anchor
    * first-1, output points, anchor last+1), or the chord between the anchors; NaN where neither. */
  void crossRestoredSurface(const RestorationRun& run);
  /** True when a beam of `run` crosses the restored surface more than 3 sigma (Eq. 9's sigma; at
    * least 1 mm) before its measured point: the point was seen, so that surface cannot lie there. */
  bool passesInFrontOfMeasurements(const RestorationRun& run) const;
  /** With resample_to_bearing_grid, restored beams take their crossings_ (or keep their measurement). */
  void resample(const RestorationRun& run);

  RestorationParameters parameters_;
  RestorationDiagnostics diagnostics_;
  ScanGeometry directions_geometry_;  // the grid `directions_` was computed for
  ScanPoints directions_;
  ScanPoints points_;
  ScanPoints output_;
  ScanPoints polyline_;
  std::vector<std::uint8_t> is_target_;
  std::vector<std::uint8_t> beam_needed_;  // per beam: its curvature value is needed
  std::vector<Eigen::Vector2d> scratch_;
  std::vector<RestorationRun> split_runs_;  // the runs after splitting (swapped into diagnostics_)
  std::vector<double> crossings_;  // range of each run beam's crossing with the restored surface, NaN: none
};

}  // namespace polarscan
