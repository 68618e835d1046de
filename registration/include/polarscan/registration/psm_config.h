#pragma once

#include <cstddef>
#include <limits>
#include <optional>

#include <polarscan/common/scan_geometry.h>

namespace polarscan {

/** \brief Parameters of the per-scan preprocessing of Polar Scan Matching (median filter, range limits,
  * segmentation), applied to the reference and the current scan alike.
  *
  * A value of 0 in a field marked "preset" means: take it from the sensor preset (see psmPreset()).
  */
struct PsmPreprocessingConfig {
  /** \brief Median filter width [beams]; default 5 (2 each side, ends repeated); odd, 1 (off) to 15. */
  int median_window = 5;
  /** \brief Readings at or below this range are never used [m]; default 0.1; range [0, range_max). */
  double range_min = 0.1;
  /** \brief Readings at or beyond this range are never used [m]; default 0 = preset: no cap beyond the
    * data (the scan's own maximum range: every reader already turns readings past the sensor's range_max
    * into no-returns), or with reference_range_cap the reference implementation's cap (10 m LMS200, 5.3 m
    * URG-04LX, 7 m UTM-30LX); range > range_min, +infinity allowed. */
  double range_max = 0.0;
  /** \brief Whether the preset range_max is the reference implementation's cap instead of the data's own
    * maximum; default false. The reference's 7-10 m caps drop the far walls that make the translation
    * observable along corridors and in halls (see docs/evaluation.md); true reproduces Diosi's PSM. */
  bool reference_range_cap = false;
  /** \brief A segment breaks where consecutive ranges differ by this much and the linear extrapolation of
    * the two previous readings misses too [m]; default 0.2; range > 0. */
  double segment_max_distance = 0.2;
};

/** \brief How the orientation step refines its best whole-beam shift to a fraction of a beam. */
enum class PsmOrientationRefinement {
  /** \brief The reference: a parabola through the errors of the best shift and its neighbours. Biased by
    * up to a few tenths of a beam where the error function is lopsided (convex range profiles). */
  kParabola,
  /** \brief Whole beams only. */
  kNone,
  /** \brief One weighted least-squares (Gauss-Newton) step on the range differences at the best shift,
    * with the reference scan's central-difference slope per beam; unbiased on noise-free scans. */
  kLeastSquares,
};

/** \brief The rows H_j of the translation step's least-squares system. */
enum class PsmTranslationJacobian {
  /** \brief Eq. (4) as the reference implementation: H_j = (cos phi_j, sin phi_j), exact only for surfaces
    * facing the sensor. Converges slowly along corridors (the side walls damp every step). */
  kBearing,
  /** \brief The exact derivative that Eq. (4) approximates, n_j . dt = (n_j . u_j) dr_j with the reference
    * surface normal n_j and beam direction u_j, solved in perpendicular distance (point-to-line in polar
    * form): rows n_j, right-hand side (n_j . u_j) dr_j, solved jointly with the rotation about the current
    * sensor (column n_j . perp(p_j - t)). Bearings without a normal, or more than 80 deg from it, stay
    * out of the system, as they stay out of the covariance (their range difference is no distance to a
    * surface; as kBearing rows they pulled the estimate along corridors: Radish keyframe pairs within
    * 5 cm / 1 deg, infinite-corridor 53.4 -> 59.1 %, docs/evaluation.md). Converges in a few iterations,
    * also in corridors and junctions where kBearing's alternation crawls. */
  kSurfaceNormal,
};

/** \brief Parameters of the iterative matching (translation step, orientation step, schedule, stop rule,
  * failure tests and covariance).
  *
  * A value of 0 in a field marked "preset" means: take it from the sensor preset (see psmPreset()).
  */
struct PsmMatchingConfig {
  /** \brief Bearings whose range difference exceeds this are left out of the translation step [m];
    * default 1.0 (use about 0.3 for laser odometry); range > 0. */
  double max_error = 1.0;
  /** \brief Weighting factor C of the translation weights w = C / (dr^2 + C) [m^2]; default 0.49 (0.7^2);
    * range > 0. */
  double weighting_factor = 0.49;
  /** \brief Robust re-weighting: each translation step uses C = min(weighting_factor, max(robust_scale_floor,
    * k sigma)^2), sigma = 1.4826 median |dr| of its usable bearings, k this factor; default 3 (Cauchy-like
    * weights that fall to 1/10 at 3 k sigma: people, open doors and wrong associations stop pulling the
    * estimate once the static surfaces agree); range >= 0 (0: the reference's fixed C). */
  double robust_scale_factor = 3.0;
  /** \brief Smallest scale of the robust weights [m]; default 0.05 (a few times the range noise of indoor
    * scanners, so a converged match is not weighted by its own noise); range > 0. */
  double robust_scale_floor = 0.05;
  /** \brief With kSurfaceNormal rows: whether every other iteration repeats the whole-beam orientation
    * search (the reference's alternation); default false: it runs once, first, and the translation step
    * refines the rotation jointly (the repeated search jitters by whole beams and lets the estimate slide
    * along corridors: simulated corridor pairs 22.5 % -> 85 % with robust weights, docs/evaluation.md).
    * kBearing rows always alternate (they carry no rotation). */
  bool repeat_orientation_search = false;
  /** \brief Motion prior: a match that ends more than this from its guess fails (kOutsideMotionBound), so
    * the caller keeps its guess (odometry) [m]; default +infinity (no bound); range > 0. Set it to what the
    * robot can move between two scans plus the guess's error, e.g. 0.5 m for 10 Hz laser odometry. */
  double max_motion_translation = std::numeric_limits<double>::infinity();
  /** \brief The same for the rotation [rad]; default +infinity; range > 0. */
  double max_motion_rotation = std::numeric_limits<double>::infinity();
  /** \brief A converged match whose translation condition (smallest / largest eigenvalue of its
    * information) is below this is rerun from +-restart_distance along its least constrained direction,
    * and the run on which most bearings agree is kept (protection against the neighbouring minima of
    * repeated structure: door recesses along a corridor); default 0.1; range [0, 1) (0: never). */
  double restart_condition = 0.1;
  /** \brief Offset of those restarts [m]; default 0.3; range > 0. */
  double restart_distance = 0.3;
  /** \brief Fewest bearings a step may use [beams]; default 0 = preset (40 for the LMS200); range >= 3. */
  std::size_t min_valid_points = 0;
  /** \brief Half-width W of the orientation search on its first step (and whenever the narrow search ends
    * on its edge) [beams]; default 0 = preset (20 for the LMS200); range >= 1. */
  int orientation_window = 0;
  /** \brief Half-width of the orientation search on later steps [beams]; default 0 = preset (5 deg worth of
    * beams); range 1 to orientation_window. */
  int orientation_refine_window = 0;
  /** \brief Rows of the translation step; default kSurfaceNormal (kBearing is the reference
    * implementation's Eq. (4), see PsmTranslationJacobian). */
  PsmTranslationJacobian translation_jacobian = PsmTranslationJacobian::kSurfaceNormal;
  /** \brief Sub-beam refinement of the orientation step with kBearing rows; default kLeastSquares
    * (kParabola is the reference implementation's, see PsmOrientationRefinement). With kSurfaceNormal rows
    * the translation step estimates the rotation jointly (its fraction of a beam included) and the
    * orientation step shifts by whole beams only (kNone). */
  PsmOrientationRefinement orientation_refinement = PsmOrientationRefinement::kLeastSquares;
  /** \brief Iteration limit (each iteration is one orientation or one translation step); default 30;
    * range >= 1. Mirrors pcl::Registration::setMaximumIterations. */
  int max_iterations = 30;
  /** \brief Stop rule, translation part: |dx| + |dy| of the last translation step [m]; default 0.004
    * (the reference 0.4 cm); range > 0. */
  double stop_translation = 0.004;
  /** \brief Stop rule, rotation part: |dtheta| of the last orientation step [rad]; default 0.0005
    * (0.03 deg); range > 0. */
  double stop_rotation = 0.0005;
  /** \brief The stop rule must hold for this many consecutive iterations; default 3; range >= 1. */
  int stop_count = 3;
  /** \brief A translation system whose smallest to largest eigenvalue ratio falls below this is singular
    * (a featureless corridor); default 0.01; range [0, 1). */
  double singular_ratio = 0.01;
  /** \brief When true, hitting max_iterations before the stop rule holds is a failure (kMaxIterations);
    * default false (as pcl::DefaultConvergenceCriteria: the last estimate is returned as converged). */
  bool failure_after_max_iterations = false;
  /** \brief Lower bound on the residual standard deviation used by the covariance [m]; default 0.01 (a
    * typical range noise; keeps a noise-free corridor's covariance large); range >= 0. */
  double residual_sigma_floor = 0.01;
  /** \brief Angle over which the residuals of neighbouring bearings share their errors, for the covariance's
    * correlation time (residualCorrelationTime over this many radians of lags, at least median_window beams)
    * [rad]; default 0.35 (20 deg). The median filter, the resampling between beams and each surface's
    * systematic misfit make neighbouring residuals move together: on the simulator's static pairs (1 cm noise,
    * exact truth) the NEES was 9.1 with independent rows, 4.9 with 5 beams of lags, and 3.4 (181 beams) and
    * 2.9 (1081 beams) with 20 deg (docs/evaluation.md); range >= 0 (0: median_window beams only). */
  double residual_correlation_span = 0.35;
  /** \brief Reference-scan surface normals (used by the covariance and the singularity test) are fitted
    * over neighbours of one segment spanning at least this length [m]; default 0.5; range > 0. */
  double normal_span = 0.5;
};

/** \brief All parameters of Polar Scan Matching, one struct per stage. */
struct PsmConfig {
  PsmPreprocessingConfig preprocessing;
  PsmMatchingConfig matching;
};

/** \brief The sensor-dependent defaults for a sensor (psm-reference.md "Defaults per sensor"):
  * range_max, min_valid_points, orientation_window and orientation_refine_window filled in. range_max is
  * +infinity (no cap beyond the data) unless `reference_range_cap`, then the reference's cap.
  *
  * LMS200 (181): 10 m, 40, 20, 5; URG-04LX: 5.3 m, 200, 80, 14; UTM-30LX (1081): 7 m, 300, 200, 20.
  * Models without a reference entry scale the LMS200 preset to their beam spacing (window 20 deg and
  * refine window 5 deg worth of beams, min_valid_points 40 as the LMS200) and keep its reference cap of
  * 10 m, except the 181-beam UTM-30LX, which keeps the UTM-30LX cap of 7 m, and the 361-beam LMS200, capped
  * at 30 m: at 0.5 deg the LMS200 runs in its 80 m mode (the MIT CSAIL and Radish logs), and a 10 m cap drops the far
  * walls that fix the translation along a corridor.
  */
PsmConfig psmPreset(SensorModel model, bool reference_range_cap = false);

/** \brief The reference implementation's behaviour (psm-reference.md), for comparisons: its range caps,
  * Eq. (4)'s bearing rows with parabolic orientation refinement and the alternating schedule, fixed weights
  * (no robust re-weighting) and no restarts. Sensor-dependent fields stay "preset". */
PsmConfig referencePsmConfig();

/** \brief The sensor preset that fits a scan grid, used when none was set explicitly.
  *
  * Rule: the first of LMS200-181, LMS200-361, URG-04LX, UTM-30LX whose beam count equals the grid's and
  * whose field of view lies within 1 deg of it; std::nullopt for any other grid.
  */
std::optional<SensorModel> presetModelForGeometry(const ScanGeometry& geometry);

/** \brief Replaces the "preset" zeros of `config` by the values of `model`, or when it is empty of
  * presetModelForGeometry(geometry), or when that is empty too of the LMS200 preset scaled to the grid's
  * beam spacing and beam count. Explicit (non-zero) values are kept.
  */
PsmConfig resolvePsmConfig(const PsmConfig& config, const ScanGeometry& geometry,
                           const std::optional<SensorModel>& model);

/** \brief Throws std::invalid_argument naming the first field of a resolved config that is out of range. */
void validatePsmConfig(const PsmConfig& config);

}  // namespace polarscan
