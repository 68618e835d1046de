#include <polarscan/registration/psm_config.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>


namespace polarscan {

namespace {

constexpr double kDegree = M_PI / 180.0;

/** The sensor-dependent fields of a preset. */
struct SensorDefaults {
  double range_max;
  std::size_t min_valid_points;
  int orientation_window;
  int orientation_refine_window;
};

/** LMS200-181 scaled to a grid: windows of 20 and 5 deg; min_valid_points stays the LMS200's 40 bearings
  * (enough to fix a pose; a share of the beams would reject sparse scans of fine grids, e.g. the 132
  * returns of a 512-beam Hokuyo in an open room against 113 = 40/181 of its beams). */
SensorDefaults scaledLms200(const ScanGeometry& g, double range_max) {
  const double beams_per_degree = kDegree / g.angle_increment;
  SensorDefaults d;
  d.range_max = range_max;
  d.min_valid_points = 40;
  // At most the grid's beams: a grid of tiny increments would not fit an int.
  const auto window = [&](double degrees) {
    const double beams = std::min(degrees * beams_per_degree, static_cast<double>(g.beam_count));
    return std::max(1, static_cast<int>(std::lround(beams)));
  };
  d.orientation_window = window(20.0);
  d.orientation_refine_window = window(5.0);
  return d;
}

SensorDefaults sensorDefaults(SensorModel model) {
  switch (model) {
    case SensorModel::kSickLms200_181: return {10.0, 40, 20, 5};
    case SensorModel::kHokuyoUrg04lx: return {5.3, 200, 80, 14};
    case SensorModel::kHokuyoUtm30lx: return {7.0, 300, 200, 20};
    // At 0.5 deg the LMS200 runs in its cm-resolution (80 m) mode, as in the MIT CSAIL and Radish logs;
    // the 10 m cap would drop the far walls that fix the translation along corridors. 30 m is the
    // LMS200's rated range at 10% reflectivity.
    case SensorModel::kSickLms200_361: return scaledLms200(sensorSpec(model).geometry, 30.0);
    case SensorModel::kHokuyoUtm30lx_181: return scaledLms200(sensorSpec(model).geometry, 7.0);
  }
  throw std::invalid_argument("unknown sensor model");
}

PsmConfig withDefaults(PsmConfig c, const SensorDefaults& d) {
  if (c.preprocessing.range_max <= 0.0)
    c.preprocessing.range_max =
        c.preprocessing.reference_range_cap ? d.range_max : std::numeric_limits<double>::infinity();
  if (c.matching.min_valid_points == 0) c.matching.min_valid_points = d.min_valid_points;
  if (c.matching.orientation_window <= 0) c.matching.orientation_window = d.orientation_window;
  if (c.matching.orientation_refine_window <= 0)
    c.matching.orientation_refine_window = std::min(d.orientation_refine_window, c.matching.orientation_window);
  return c;
}

void require(bool ok, const char* field, const char* range, double value) {
  if (!ok)
    throw std::invalid_argument(std::string("PSM parameter ") + field + " = " + std::to_string(value) +
                                " is out of range (" + std::string(range) + ")");
}

}  // namespace

PsmConfig psmPreset(SensorModel model, bool reference_range_cap) {
  PsmConfig config;
  config.preprocessing.reference_range_cap = reference_range_cap;
  return withDefaults(config, sensorDefaults(model));
}

PsmConfig referencePsmConfig() {
  PsmConfig c;
  c.preprocessing.reference_range_cap = true;
  c.matching.translation_jacobian = PsmTranslationJacobian::kBearing;
  c.matching.orientation_refinement = PsmOrientationRefinement::kParabola;
  c.matching.repeat_orientation_search = true;
  c.matching.robust_scale_factor = 0.0;
  c.matching.restart_condition = 0.0;
  return c;
}

std::optional<SensorModel> presetModelForGeometry(const ScanGeometry& geometry) {
  for (SensorModel m : {SensorModel::kSickLms200_181, SensorModel::kSickLms200_361, SensorModel::kHokuyoUrg04lx,
                        SensorModel::kHokuyoUtm30lx}) {
    const ScanGeometry g = sensorSpec(m).geometry;
    if (g.beam_count == geometry.beam_count && std::abs(g.fieldOfView() - geometry.fieldOfView()) <= kDegree) return m;
  }
  return std::nullopt;
}

PsmConfig resolvePsmConfig(const PsmConfig& config, const ScanGeometry& geometry,
                           const std::optional<SensorModel>& model) {
  const std::optional<SensorModel> chosen = model ? model : presetModelForGeometry(geometry);
  return withDefaults(config, chosen ? sensorDefaults(*chosen) : scaledLms200(geometry, 10.0));
}

void validatePsmConfig(const PsmConfig& config) {
  const PsmPreprocessingConfig& p = config.preprocessing;
  const PsmMatchingConfig& m = config.matching;
  require(p.median_window >= 1 && p.median_window <= 15 && p.median_window % 2 == 1, "median_window",
          "odd, 1 to 15", p.median_window);
  require(p.range_min >= 0.0, "range_min", ">= 0", p.range_min);
  require(p.range_max > p.range_min, "range_max", "> range_min", p.range_max);
  require(p.segment_max_distance > 0.0, "segment_max_distance", "> 0", p.segment_max_distance);
  require(m.max_error > 0.0, "max_error", "> 0", m.max_error);
  require(m.weighting_factor > 0.0, "weighting_factor", "> 0", m.weighting_factor);
  require(m.robust_scale_factor >= 0.0 && std::isfinite(m.robust_scale_factor), "robust_scale_factor", ">= 0",
          m.robust_scale_factor);
  require(m.robust_scale_floor > 0.0 && std::isfinite(m.robust_scale_floor), "robust_scale_floor", "> 0 m",
          m.robust_scale_floor);
  require(m.max_motion_translation > 0.0, "max_motion_translation", "> 0 m", m.max_motion_translation);
  require(m.max_motion_rotation > 0.0, "max_motion_rotation", "> 0 rad", m.max_motion_rotation);
  require(m.restart_condition >= 0.0 && m.restart_condition < 1.0, "restart_condition", "[0, 1)", m.restart_condition);
  require(m.restart_distance > 0.0 && std::isfinite(m.restart_distance), "restart_distance", "> 0 m", m.restart_distance);
  require(m.min_valid_points >= 3, "min_valid_points", ">= 3", static_cast<double>(m.min_valid_points));
  require(m.orientation_window >= 1, "orientation_window", ">= 1", m.orientation_window);
  require(m.orientation_refine_window >= 1 && m.orientation_refine_window <= m.orientation_window,
          "orientation_refine_window", "1 to orientation_window", m.orientation_refine_window);
  require(m.max_iterations >= 1, "max_iterations", ">= 1", m.max_iterations);
  require(m.stop_translation > 0.0, "stop_translation", "> 0", m.stop_translation);
  require(m.stop_rotation > 0.0, "stop_rotation", "> 0", m.stop_rotation);
  require(m.stop_count >= 1, "stop_count", ">= 1", m.stop_count);
  require(m.singular_ratio >= 0.0 && m.singular_ratio < 1.0, "singular_ratio", "[0, 1)", m.singular_ratio);
  require(m.residual_sigma_floor >= 0.0, "residual_sigma_floor", ">= 0", m.residual_sigma_floor);
  require(m.normal_span > 0.0, "normal_span", "> 0", m.normal_span);
  require(m.residual_correlation_span >= 0.0 && std::isfinite(m.residual_correlation_span), "residual_correlation_span",
          ">= 0", m.residual_correlation_span);
}

}  // namespace polarscan
