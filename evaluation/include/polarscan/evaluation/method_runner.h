#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <polarscan/correlative/correlative_scan_matcher.h>
#include <polarscan/evaluation/method.h>
#include <polarscan/filters/scan_restorer.h>
#include <polarscan/pointline/point_to_line_refinement.h>
#include <polarscan/registration/psm_config.h>
#include <polarscan/robust/robust_scan_matching.h>

namespace polarscan {
namespace evaluation {

/** \brief A scan as the evaluation handles it: one point per beam in bearing order, NaN for no return. */
using ScanCloud = pcl::PointCloud<pcl::PointXYZ>;

/** \brief What one match produced. The pose is never NaN: a non-finite result is reported as not converged
  * and the pose is then the guess. */
struct MatchOutcome {
  /** \brief Pose of the current sensor in the reference sensor frame: x [m], y [m], theta [rad] in (-pi, pi]. */
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  /** \brief The matcher's hasConverged() and a finite result. */
  bool converged = false;
  /** \brief Iterations the matcher ran. */
  int iterations = 0;
  /** \brief Wall time of the matcher alone (setup, alignment; for `+moved` methods every match and rematch of
    * the pipeline) [us]. */
  double match_us = 0.0;
  /** \brief Wall time restoring both scans [us]: the paper's restoration of each scan, or for `+moved` methods
    * detecting the moved returns in both scans and removing or restoring them (all rounds); 0 otherwise. */
  double restore_us = 0.0;
  /** \brief Why the match failed; empty when it converged. */
  std::string reason;
  /** \brief Covariance of (x, y, theta) [m^2, rad^2 and mixed] from PSM and the robust pipeline; NaN for
    * matchers that report none (ICP, NDT) and for matches that did not run. */
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(std::nan(""));
};

/** \brief Parameters of pcl::IterativeClosestPoint for the `icp` and `icp2d` methods, chosen for indoor 2D
  * scans matched from an odometry guess (motion up to ~0.5 m / 15 deg between scans).
  */
struct IcpConfig {
  /** \brief Largest point-to-point distance of a correspondence [m]; default 0.5, range > 0. Larger than
    * the expected guess error, small enough to reject a person in front of a wall. */
  double max_correspondence_distance = 0.5;
  /** \brief Iteration limit; default 50, range >= 1. */
  int max_iterations = 50;
  /** \brief Stop when an iteration moves the estimate by less than this squared translation [m^2];
    * default 1e-8 (0.1 mm), range >= 0. */
  double transformation_epsilon = 1e-8;
  /** \brief Stop when the mean squared correspondence distance changes by less than this [m^2];
    * default 1e-8, range >= 0. */
  double euclidean_fitness_epsilon = 1e-8;
};

/** \brief Parameters of pcl::NormalDistributionsTransform2D for the `ndt2d` method. The grid is laid in the
  * reference sensor frame, centred on the sensor. */
struct Ndt2dConfig {
  /** \brief Cell size [m]; default 1.0, range > 0. With 0.5 m cells or full Newton steps NDT2D diverged on
    * half of the test room's pairs (0-0.3 m, 0-9 deg from a zero guess); 1 m cells and 0.1 steps solved all. */
  double grid_step = 1.0;
  /** \brief Half side of the grid [m]; default 20, range > grid_step (a 40 m x 40 m grid around the
    * reference sensor). */
  double grid_extent = 20.0;
  /** \brief Newton step scale for x, y and theta; default 0.1, range (0, 1] (1 = full Newton steps). */
  double optimization_step = 0.1;
  /** \brief Iteration limit; default 50, range >= 1. */
  int max_iterations = 50;
  /** \brief Stop when an iteration moves the estimate by less than this squared translation [m^2];
    * default 1e-8, range >= 0 (0 disables the translation test). */
  double transformation_epsilon = 1e-8;
  /** \brief Stop when an iteration rotates the estimate by less than this [rad]; default 1e-3,
    * range >= 0 (0 disables the rotation test). */
  double transformation_rotation_epsilon = 1e-3;
};

/** \brief Parameters of every matcher. */
struct MatcherConfig {
  /** \brief PSM's parameters ("preset" zeros follow each scan's geometry, or `psm_sensor`). */
  PsmConfig psm;
  /** \brief PSM's sensor preset; empty (default): the preset that fits the reference scan's grid. */
  std::optional<SensorModel> psm_sensor;
  IcpConfig icp;
  Ndt2dConfig ndt2d;
  /** \brief The restoration filter's parameters (defaults: the paper's, see filters/scan_restorer.h); the
    * method's interpolation overrides `restoration.interpolation`. */
  RestorationParameters restoration;
  /** \brief The robust pipeline of `+moved` methods (its restoration is `restoration` above; handling and
    * interpolation follow the method). */
  RobustMatchingConfig robust;
  /** \brief The correlative search of `+wide` methods (CorrelativeScanMatching; the matcher refines it). */
  CorrelativeMatcherConfig wide;
  /** \brief Its window around the guess [m, m, rad]; default +-0.5 m, +-20 deg. */
  SearchWindow wide_window{0.5, 0.5, 20.0 * M_PI / 180.0};
  /** \brief The point-to-line refinement of `+refine` methods (PointToLineRefinement::defaultConfig()). */
  RefinementConfig refine = PointToLineRefinement<pcl::PointXYZ, pcl::PointXYZ>::defaultConfig();
  /** \brief Fewer finite points than this in either (restored) scan fail before matching; default 3,
    * range >= 3. */
  std::size_t min_valid_points = 3;
};

/** \brief Runs one Method on scan pairs: optional ScanRestoration of both scans, then the matcher, timing
  * each stage. Holds the configured matcher and filter, so reuse one runner for many pairs.
  *
  * Conventions as pcl::Registration's: source = current scan, target = reference scan; the result is the
  * pose of the current sensor in the reference frame. ICP and NDT see the NaN-free clouds.
  *
  * Thread safety: one runner per thread (match() uses the runner's matcher and filter); scans may be shared.
  */
class MethodRunner {
 public:
  using Ptr = std::shared_ptr<MethodRunner>;
  using ConstPtr = std::shared_ptr<const MethodRunner>;

  /** \throws MethodError when the method needs a component this build lacks. */
  explicit MethodRunner(const Method& method, const MatcherConfig& config = MatcherConfig());
  ~MethodRunner();
  MethodRunner(MethodRunner&&) noexcept;
  MethodRunner& operator=(MethodRunner&&) noexcept;

  /** \brief Matches `current` against `reference` starting from `guess` (x [m], y [m], theta [rad]: the
    * expected pose of the current sensor in the reference frame). Never throws for bad scans: they give
    * converged == false and a reason. */
  MatchOutcome match(const ScanCloud& reference, const ScanCloud& current, const Eigen::Vector3d& guess);

  const Method& getMethod() const;
  const MatcherConfig& getConfig() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


}  // namespace evaluation
}  // namespace polarscan
