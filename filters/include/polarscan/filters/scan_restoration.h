#pragma once

#include <string>

#include <pcl/filters/filter.h>

#include <polarscan/filters/scan_restorer.h>

namespace polarscan {

/** \brief Scan restoration (Lee, Lee & Lee 2013) as a PCL filter: replaces the points of small segments
  * (dynamic obstacles such as legs, Eq. 13) and of gradient-bounded runs (opened doors, Eq. 14) by an
  * interpolation of the static surface around them, before a scan matcher (PolarScanMatching, ICP).
  *
  * The input is a scan cloud (see common/scan_cloud.h): x, y in the sensor frame, ideally one point per
  * beam in bearing order with NaN for no return. The output keeps that layout: one point per beam of the
  * scan's grid (width = N, height = 1, is_dense = false), NaN where there was no return. Fields other than
  * x and y are copied from the beam's input point. Indices (setIndices) are ignored: the restoration needs
  * the whole scan. Scans with fewer than 3 returns are passed through unchanged.
  *
  * Errors follow PCL's filters: filter() never throws. A cloud that does not fit the scan model or the set
  * geometry, or a parameter out of range, gives PCL_ERROR("[pcl::ScanRestoration::applyFilter] <reason>"),
  * an empty output (width = height = 0) and getFailureMessage() = the reason (docs/reliability.md).
  * setScanGeometry() throws ScanModelError at once on an invalid grid (a programming error).
  *
  * Thread safety: one filter per thread. Different filters may read the same input cloud concurrently.
  */
template <typename PointT>
class ScanRestoration : public pcl::Filter<PointT> {
  using pcl::Filter<PointT>::input_;
  using pcl::Filter<PointT>::filter_name_;
  using PointCloud = typename pcl::Filter<PointT>::PointCloud;

 public:
  using Ptr = pcl::shared_ptr<ScanRestoration<PointT>>;
  using ConstPtr = pcl::shared_ptr<const ScanRestoration<PointT>>;

  ScanRestoration() { filter_name_ = "ScanRestoration"; }

  /** \brief Interpolation of Section 3.4; default kLinear. */
  void setInterpolation(Interpolation interpolation) { parameters().interpolation = interpolation; }
  Interpolation getInterpolation() const { return parameters().interpolation; }

  /** \brief Segmentation method of Section 3.1; default kAdaptiveBreakpoint. */
  void setSegmentation(SegmentationMethod method) { parameters().segmentation.method = method; }
  SegmentationMethod getSegmentation() const { return parameters().segmentation.method; }

  /** \brief ABD angle lambda [rad]; default 10 deg; range (angle increment, pi/2]. */
  void setBreakpointAngle(double lambda) { parameters().segmentation.lambda = lambda; }
  double getBreakpointAngle() const { return parameters().segmentation.lambda; }

  /** \brief ABD range noise sigma of Eq. (9) [m]; default 0.01; range >= 0. */
  void setRangeNoise(double sigma) { parameters().segmentation.sigma = sigma; }
  double getRangeNoise() const { return parameters().segmentation.sigma; }

  /** \brief Distance threshold D of Eq. (5) for kDistance [m]; default 0.1; range > 0. */
  void setBreakpointDistance(double distance) { parameters().segmentation.distance = distance; }
  double getBreakpointDistance() const { return parameters().segmentation.distance; }

  /** \brief Threshold U of Eq. (10) [m]; default 0.01; range > 0. */
  void setLengthTolerance(double u) { parameters().length_tolerance = u; }
  double getLengthTolerance() const { return parameters().length_tolerance; }

  /** \brief c1, c2 of Eq. (13) [fractions of N]; default 0.035, 0.062 (Table A1); 0 <= c1 <= c2 <= 1.
    * computeTargetSizeBounds() derives them from Appendix A. */
  void setTargetSizeBounds(double c1, double c2) {
    parameters().targets.c1 = c1;
    parameters().targets.c2 = c2;
  }
  double getMinTargetFraction() const { return parameters().targets.c1; }
  double getMaxTargetFraction() const { return parameters().targets.c2; }

  /** \brief Gradient threshold p of Eq. (14) [rad]; default 30 deg; range (0, pi]. */
  void setGradientThreshold(double p) { parameters().targets.gradient_threshold = p; }
  double getGradientThreshold() const { return parameters().targets.gradient_threshold; }

  /** \brief Largest closure error of a curvature chain before the Cartesian interpolation replaces it
    * [fraction of the anchor distance d]; default 0.5; range > 0. */
  void setMaxChainClosure(double fraction) { parameters().max_chain_closure = fraction; }
  double getMaxChainClosure() const { return parameters().max_chain_closure; }

  /** \brief Put restored beams back on their own bearings (see ScanRestorer); default true. Keep it on
    * when the output feeds PolarScanMatching, which reads ranges on a regular bearing grid. */
  void setResampleToBearingGrid(bool resample) { parameters().resample_to_bearing_grid = resample; }
  bool getResampleToBearingGrid() const { return parameters().resample_to_bearing_grid; }

  /** \brief The scan's bearing grid; when not set (default) it is inferred from each input cloud. */
  void setScanGeometry(const ScanGeometry& geometry) {
    geometry.validate();
    geometry_ = geometry;
    has_geometry_ = true;
  }
  /** \brief Back to inferring the grid from each input cloud. */
  void clearScanGeometry() { has_geometry_ = false; }
  const ScanGeometry& getScanGeometry() const { return geometry_; }

  /** \brief All parameters at once. */
  void setParameters(const RestorationParameters& p) { restorer_.setParameters(p); }
  const RestorationParameters& getParameters() const { return restorer_.getParameters(); }

  /** \brief Why the last filter() gave an empty output; empty when it succeeded. */
  const std::string& getFailureMessage() const { return failure_; }

  /** \brief Segments, curvature function, targets and runs of the last filter() call. */
  const RestorationDiagnostics& getDiagnostics() const { return restorer_.getDiagnostics(); }

 protected:
  void applyFilter(PointCloud& output) override;

 private:
  /** \brief The restoration itself; throws on bad input (applyFilter reports it the PCL way). */
  void restore(PointCloud& output);
  RestorationParameters& parameters() { return restorer_.parameters(); }
  const RestorationParameters& parameters() const { return restorer_.getParameters(); }

  ScanRestorer restorer_;
  ScanGeometry geometry_;
  bool has_geometry_ = false;
  PolarScan scan_;
  std::string failure_;
};

}  // namespace polarscan

#ifdef PCL_NO_PRECOMPILE
#include <polarscan/filters/impl/scan_restoration.hpp>
#endif
