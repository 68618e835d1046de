#include <polarscan/parameters/parameter_table.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <type_traits>
#include <utility>

namespace polarscan {
namespace parameters {

using evaluation::MatcherConfig;

std::string formatDouble(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) return ".nan";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, value).ptr;
  return std::string(buf, end);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double parseReal(const std::string& text) {
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "inf", "+inf", "infinity"})
    if (text == inf) return kInf;
  for (const char* inf : {"-.inf", "-.Inf", "-inf"})
    if (text == inf) return -kInf;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || std::isnan(value) || std::isinf(value))
    throw ParameterError("'" + text + "' is not a number");
  return value;
}

long long parseInteger(const std::string& text) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw ParameterError("'" + text + "' is not an integer");
  return value;
}

bool parseBool(const std::string& text) {
  for (const char* yes : {"true", "True", "TRUE", "1", "yes", "on"})
    if (text == yes) return true;
  for (const char* no : {"false", "False", "FALSE", "0", "no", "off"})
    if (text == no) return false;
  throw ParameterError("'" + text + "' is not a boolean (true|false)");
}

std::string flagName(const std::string& name) {
  std::string flag = name;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

namespace {

Parameter base(std::string section, std::string name, std::string unit, std::string range, std::string help,
               std::string alias = "") {
  Parameter p;
  p.section = std::move(section);
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.range = std::move(range);
  p.help = std::move(help);
  p.alias = std::move(alias);
  return p;
}

/** A double reached through `access` (a generic lambda returning a reference into the config). */
template <typename Access>
Parameter real(Parameter p, Access access, std::function<bool(double, const MatcherConfig&)> ok) {
  p.parse = [access](MatcherConfig& c, const std::string& t) { access(c) = parseReal(t); };
  p.format = [access](const MatcherConfig& c) { return formatDouble(access(c)); };
  p.valid = [access, ok](const MatcherConfig& c) { return ok(access(c), c); };
  return p;
}

template <typename Access>
Parameter integer(Parameter p, Access access, std::function<bool(long long, const MatcherConfig&)> ok) {
  p.parse = [access](MatcherConfig& c, const std::string& t) {
    const long long v = parseInteger(t);
    using T = std::decay_t<decltype(access(c))>;
    bool fits = v >= 0;
    if constexpr (std::is_signed_v<T>)
      fits = v >= static_cast<long long>(std::numeric_limits<T>::min()) &&
             v <= static_cast<long long>(std::numeric_limits<T>::max());
    else
      fits = fits && static_cast<unsigned long long>(v) <= std::numeric_limits<T>::max();
    if (!fits) throw ParameterError("'" + t + "' is out of the integer's range");
    access(c) = static_cast<T>(v);
  };
  p.format = [access](const MatcherConfig& c) { return std::to_string(access(c)); };
  p.valid = [access, ok](const MatcherConfig& c) { return ok(static_cast<long long>(access(c)), c); };
  return p;
}

template <typename Access>
Parameter boolean(Parameter p, Access access) {
  p.range = "true|false";
  p.parse = [access](MatcherConfig& c, const std::string& t) { access(c) = parseBool(t); };
  p.format = [access](const MatcherConfig& c) { return std::string(access(c) ? "true" : "false"); };
  p.valid = [](const MatcherConfig&) { return true; };
  return p;
}

/** An enum with named values (the first name of each value is the one written). */
template <typename E, typename Access>
Parameter choice(Parameter p, std::vector<std::pair<std::string, E>> names, Access access) {
  for (const auto& n : names) p.range += (p.range.empty() ? "" : "|") + n.first;
  p.parse = [access, names](MatcherConfig& c, const std::string& t) {
    for (const auto& n : names)
      if (t == n.first) {
        access(c) = n.second;
        return;
      }
    throw ParameterError("unknown value '" + t + "'");
  };
  p.format = [access, names](const MatcherConfig& c) {
    for (const auto& n : names)
      if (access(c) == n.second) return n.first;
    return std::string("?");
  };
  p.valid = [](const MatcherConfig&) { return true; };
  return p;
}

bool positive(double v, const MatcherConfig&) { return v > 0.0; }
bool positiveFinite(double v, const MatcherConfig&) { return v > 0.0 && std::isfinite(v); }
bool nonNegative(double v, const MatcherConfig&) { return v >= 0.0 && std::isfinite(v); }
bool unitInterval(double v, const MatcherConfig&) { return v >= 0.0 && v < 1.0; }

/** The PSM max_range text: a number, "none" (no cap), "reference" (the reference implementation's cap). */
void parseMaxRange(MatcherConfig& c, const std::string& t) {
  PsmPreprocessingConfig& p = c.psm.preprocessing;
  if (t == "reference") {
    p.reference_range_cap = true;
    p.range_max = 0.0;
  } else if (t == "none") {
    p.range_max = kInf;
  } else {
    p.range_max = parseReal(t);
  }
}

std::vector<Parameter> buildPsm() {
  std::vector<Parameter> t;
  {
    Parameter p = base("psm", "settings", "", "polarscan|reference",
                       "base of every PSM parameter, applied first: polarscan (robust weights, no range cap, "
                       "restarts) or reference (Diosi's PSM: 10/7 m caps, fixed weights, Eq. 4 rows, alternating "
                       "orientation search)",
                       "psm-settings");
    p.parse = [](MatcherConfig& c, const std::string& v) {
      if (v == "reference")
        c.psm = referencePsmConfig();
      else if (v == "polarscan")
        c.psm = PsmConfig();
      else
        throw ParameterError("unknown value '" + v + "'");
    };
    p.valid = [](const MatcherConfig&) { return true; };
    t.push_back(p);
  }
  {
    Parameter p = base("psm", "sensor", "", "auto|lms200|lms200-361|urg04lx|utm30lx|utm30lx-181",
                       "sensor preset of the 'preset' fields (range cap, windows, min_valid_points); auto: the "
                       "preset that fits the reference scan's grid");
    p.parse = [](MatcherConfig& c, const std::string& v) {
      if (v == "auto") {
        c.psm_sensor.reset();
        return;
      }
      try {
        c.psm_sensor = parseSensorModel(v);
      } catch (const ScanModelError&) {
        throw ParameterError("unknown value '" + v + "'");
      }
    };
    p.format = [](const MatcherConfig& c) {
      return c.psm_sensor ? std::string(sensorSpec(*c.psm_sensor).name) : std::string("auto");
    };
    p.valid = [](const MatcherConfig&) { return true; };
    t.push_back(p);
  }
  t.push_back(integer(base("psm", "median_window", "beams", "odd, 1 to 15", "median filter width"),
                      [](auto& c) -> auto& { return c.psm.preprocessing.median_window; },
                      [](long long v, const MatcherConfig&) { return v >= 1 && v <= 15 && v % 2 == 1; }));
  t.push_back(real(base("psm", "min_range", "m", "[0, max_range)", "readings at or below this range are never used"),
                   [](auto& c) -> auto& { return c.psm.preprocessing.range_min; },
                   [](double v, const MatcherConfig& c) {
                     const double max = c.psm.preprocessing.range_max;
                     return v >= 0.0 && std::isfinite(v) && (max == 0.0 || v < max);
                   }));
  {
    Parameter p = real(base("psm", "max_range", "m",
                            "> min_range; 0 = preset (no cap, or the reference's with reference_range_cap); "
                            ".inf or none = no cap; reference = the reference implementation's cap",
                            "readings at or beyond this range are never used"),
                       [](auto& c) -> auto& { return c.psm.preprocessing.range_max; },
                       [](double v, const MatcherConfig& c) { return v == 0.0 || v > c.psm.preprocessing.range_min; });
    p.parse = parseMaxRange;
    t.push_back(p);
  }
  t.push_back(boolean(base("psm", "reference_range_cap", "", "",
                           "the preset max_range is the reference implementation's cap (10 m LMS200, 5.3 m URG-04LX, "
                           "7 m UTM-30LX) instead of none"),
                      [](auto& c) -> auto& { return c.psm.preprocessing.reference_range_cap; }));
  t.push_back(real(base("psm", "segment_max_distance", "m", "> 0", "range jump that breaks a segment"),
                   [](auto& c) -> auto& { return c.psm.preprocessing.segment_max_distance; }, positive));
  t.push_back(real(base("psm", "max_error", "m", "> 0", "bearings whose range difference exceeds this are left out"),
                   [](auto& c) -> auto& { return c.psm.matching.max_error; }, positive));
  t.push_back(real(base("psm", "weighting_factor", "m^2", "> 0", "C of the translation weights C / (dr^2 + C)"),
                   [](auto& c) -> auto& { return c.psm.matching.weighting_factor; }, positive));
  t.push_back(real(base("psm", "robust_scale_factor", "-", ">= 0 (0: the reference's fixed weights)",
                        "k of the robust re-weighting C = min(C, max(floor, k 1.4826 median|dr|)^2)", "psm-robust-scale"),
                   [](auto& c) -> auto& { return c.psm.matching.robust_scale_factor; }, nonNegative));
  t.push_back(real(base("psm", "robust_scale_floor", "m", "> 0", "smallest scale of the robust weights"),
                   [](auto& c) -> auto& { return c.psm.matching.robust_scale_floor; }, positiveFinite));
  t.push_back(boolean(base("psm", "repeat_orientation_search", "", "",
                           "repeat the whole-beam orientation search every other iteration (the reference's schedule)",
                           "psm-repeat-orientation"),
                      [](auto& c) -> auto& { return c.psm.matching.repeat_orientation_search; }));
  t.push_back(real(base("psm", "motion_bound_translation", "m", "> 0 (.inf: no bound)",
                        "motion prior: a match ending farther from its guess fails and the guess stands"),
                   [](auto& c) -> auto& { return c.psm.matching.max_motion_translation; }, positive));
  t.push_back(real(base("psm", "motion_bound_rotation", "rad", "> 0 (.inf: no bound)", "the same for the rotation"),
                   [](auto& c) -> auto& { return c.psm.matching.max_motion_rotation; }, positive));
  t.push_back(real(base("psm", "restart_condition", "-", "[0, 1) (0: never)",
                       "restart along the weak direction below this translation condition", "psm-restart-condition"),
                   [](auto& c) -> auto& { return c.psm.matching.restart_condition; }, unitInterval));
  t.push_back(real(base("psm", "restart_distance", "m", "> 0", "offset of those restarts"),
                   [](auto& c) -> auto& { return c.psm.matching.restart_distance; }, positiveFinite));
  t.push_back(integer(base("psm", "min_valid_points", "beams", ">= 3; 0 = preset", "fewest bearings a step may use"),
                      [](auto& c) -> auto& { return c.psm.matching.min_valid_points; },
                      [](long long v, const MatcherConfig&) { return v == 0 || v >= 3; }));
  t.push_back(integer(base("psm", "orientation_window", "beams", ">= 1; 0 = preset",
                           "half-width of the first orientation search"),
                      [](auto& c) -> auto& { return c.psm.matching.orientation_window; },
                      [](long long v, const MatcherConfig&) { return v >= 0; }));
  t.push_back(integer(base("psm", "orientation_refine_window", "beams", "1 to orientation_window; 0 = preset",
                           "half-width of the later orientation searches"),
                      [](auto& c) -> auto& { return c.psm.matching.orientation_refine_window; },
                      [](long long v, const MatcherConfig& c) {
                        const int w = c.psm.matching.orientation_window;
                        return v == 0 || (v >= 1 && (w == 0 || v <= w));
                      }));
  t.push_back(choice(base("psm", "translation_jacobian", "", "", "rows of the translation step (bearing: the reference's Eq. 4)"),
                     std::vector<std::pair<std::string, PsmTranslationJacobian>>{
                         {"surface-normal", PsmTranslationJacobian::kSurfaceNormal},
                         {"bearing", PsmTranslationJacobian::kBearing}},
                     [](auto& c) -> auto& { return c.psm.matching.translation_jacobian; }));
  t.push_back(choice(base("psm", "orientation_refinement", "", "",
                          "sub-beam orientation refinement with bearing rows (parabola: the reference's)"),
                     std::vector<std::pair<std::string, PsmOrientationRefinement>>{
                         {"least-squares", PsmOrientationRefinement::kLeastSquares},
                         {"parabola", PsmOrientationRefinement::kParabola},
                         {"none", PsmOrientationRefinement::kNone}},
                     [](auto& c) -> auto& { return c.psm.matching.orientation_refinement; }));
  t.push_back(integer(base("psm", "maximum_iterations", "iterations", ">= 1",
                           "iteration limit (orientation and translation steps together)"),
                      [](auto& c) -> auto& { return c.psm.matching.max_iterations; },
                      [](long long v, const MatcherConfig&) { return v >= 1; }));
  t.push_back(real(base("psm", "stop_translation", "m", "> 0", "stop rule: |dx| + |dy| of the last translation step"),
                   [](auto& c) -> auto& { return c.psm.matching.stop_translation; }, positive));
  t.push_back(real(base("psm", "stop_rotation", "rad", "> 0", "stop rule: |dtheta| of the last orientation step"),
                   [](auto& c) -> auto& { return c.psm.matching.stop_rotation; }, positive));
  t.push_back(integer(base("psm", "stop_count", "iterations", ">= 1", "the stop rule must hold this many iterations in a row"),
                      [](auto& c) -> auto& { return c.psm.matching.stop_count; },
                      [](long long v, const MatcherConfig&) { return v >= 1; }));
  t.push_back(real(base("psm", "singular_ratio", "-", "[0, 1)",
                        "smallest / largest eigenvalue ratio under which the translation is singular"),
                   [](auto& c) -> auto& { return c.psm.matching.singular_ratio; }, unitInterval));
  t.push_back(boolean(base("psm", "failure_after_max_iterations", "", "",
                           "reaching maximum_iterations before the stop rule holds is a failure"),
                      [](auto& c) -> auto& { return c.psm.matching.failure_after_max_iterations; }));
  t.push_back(real(base("psm", "residual_sigma_floor", "m", ">= 0", "lower bound of the covariance's residual sigma"),
                   [](auto& c) -> auto& { return c.psm.matching.residual_sigma_floor; },
                   [](double v, const MatcherConfig&) { return v >= 0.0; }));
  t.push_back(real(base("psm", "normal_span", "m", "> 0", "span of the neighbours a reference normal is fitted to"),
                   [](auto& c) -> auto& { return c.psm.matching.normal_span; }, positive));
  t.push_back(real(base("psm", "residual_correlation_span", "rad", ">= 0",
                        "angle over which neighbouring residuals share errors (the covariance's correlation time)"),
                   [](auto& c) -> auto& { return c.psm.matching.residual_correlation_span; },
                   [](double v, const MatcherConfig&) { return v >= 0.0; }));
  return t;
}

std::vector<Parameter> buildRestoration() {
  std::vector<Parameter> t;
  t.push_back(choice(base("restoration", "interpolation", "", "",
                          "Section 3.4 (in match and eval the method's, e.g. psm+linear, wins)"),
                     std::vector<std::pair<std::string, Interpolation>>{{"linear", Interpolation::kLinear},
                                                                        {"nearest", Interpolation::kNearest},
                                                                        {"polynomial", Interpolation::kPolynomial},
                                                                        {"cartesian", Interpolation::kCartesian}},
                     [](auto& c) -> auto& { return c.restoration.interpolation; }));
  t.push_back(choice(base("restoration", "segmentation", "", "",
                          "Section 3.1: abd (adaptive breakpoints, Eqs. 6-9) or distance (Eq. 5)"),
                     std::vector<std::pair<std::string, SegmentationMethod>>{
                         {"abd", SegmentationMethod::kAdaptiveBreakpoint}, {"distance", SegmentationMethod::kDistance}},
                     [](auto& c) -> auto& { return c.restoration.segmentation.method; }));
  t.push_back(real(base("restoration", "breakpoint_angle", "rad", "(angle increment, pi/2]", "ABD angle lambda, Eq. (9)"),
                   [](auto& c) -> auto& { return c.restoration.segmentation.lambda; },
                   [](double v, const MatcherConfig&) { return v > 0.0 && v <= M_PI / 2.0; }));
  t.push_back(real(base("restoration", "range_noise", "m", ">= 0", "ABD range noise sigma, Eq. (9)"),
                   [](auto& c) -> auto& { return c.restoration.segmentation.sigma; }, nonNegative));
  t.push_back(real(base("restoration", "breakpoint_distance", "m", "> 0", "distance threshold D of Eq. (5)"),
                   [](auto& c) -> auto& { return c.restoration.segmentation.distance; }, positiveFinite));
  t.push_back(real(base("restoration", "length_tolerance", "m", "> 0", "threshold U of Eq. (10)"),
                   [](auto& c) -> auto& { return c.restoration.length_tolerance; }, positiveFinite));
  t.push_back(real(base("restoration", "min_target_fraction", "fraction of the beams", "[0, max_target_fraction]",
                        "c1 of Eq. (13): smallest target segment", "c1"),
                   [](auto& c) -> auto& { return c.restoration.targets.c1; },
                   [](double v, const MatcherConfig& c) { return v >= 0.0 && v <= c.restoration.targets.c2; }));
  t.push_back(real(base("restoration", "max_target_fraction", "fraction of the beams", "[min_target_fraction, 1]",
                        "c2 of Eq. (13): largest target segment", "c2"),
                   [](auto& c) -> auto& { return c.restoration.targets.c2; },
                   [](double v, const MatcherConfig& c) { return v >= c.restoration.targets.c1 && v <= 1.0; }));
  t.push_back(real(base("restoration", "gradient_threshold", "rad", "(0, pi]", "curvature-gradient threshold p of Eq. (14)"),
                   [](auto& c) -> auto& { return c.restoration.targets.gradient_threshold; },
                   [](double v, const MatcherConfig&) { return v > 0.0 && v <= M_PI; }));
  t.push_back(real(base("restoration", "max_chain_closure", "fraction of d", "> 0 (.inf: never)",
                        "largest closure error of a curvature chain before the Cartesian interpolation replaces it"),
                   [](auto& c) -> auto& { return c.restoration.max_chain_closure; }, positive));
  t.push_back(boolean(base("restoration", "resample_to_bearing_grid", "", "",
                           "put restored points back on their beams' bearings (PSM needs it)"),
                      [](auto& c) -> auto& { return c.restoration.resample_to_bearing_grid; }));
  return t;
}

std::vector<Parameter> buildRobust() {
  std::vector<Parameter> t;
  t.push_back(integer(base("robust", "max_rounds", "rounds", "1 to 10",
                           "detect-and-rematch rounds after the first match (methods +moved)"),
                      [](auto& c) -> auto& { return c.robust.max_rounds; },
                      [](long long v, const MatcherConfig&) { return v >= 1 && v <= 10; }));
  t.push_back(real(base("robust", "fallback_translation_sigma", "m", ">= 0",
                        "translation sigma of a first match without covariance (ICP, NDT, not converged)"),
                   [](auto& c) -> auto& { return c.robust.fallback_translation_sigma; }, nonNegative));
  t.push_back(real(base("robust", "fallback_rotation_sigma", "rad", ">= 0", "the same for the rotation"),
                   [](auto& c) -> auto& { return c.robust.fallback_rotation_sigma; }, nonNegative));
  t.push_back(real(base("robust", "moved_range_noise", "m", ">= 0", "moved-return detection: range noise of one return"),
                   [](auto& c) -> auto& { return c.robust.detection.range_noise; }, nonNegative));
  t.push_back(real(base("robust", "moved_confidence", "standard deviations", "> 0",
                        "k of the margin past a return that the other scan's rays must reach"),
                   [](auto& c) -> auto& { return c.robust.detection.confidence; }, positiveFinite));
  t.push_back(real(base("robust", "moved_min_margin", "m", "> 0", "smallest such margin"),
                   [](auto& c) -> auto& { return c.robust.detection.min_margin; }, positiveFinite));
  t.push_back(integer(base("robust", "moved_neighbour_beams", "beams", "1 to 9",
                           "beams of the other scan nearest a projected return that must all reach past it"),
                      [](auto& c) -> auto& { return c.robust.detection.neighbour_beams; },
                      [](long long v, const MatcherConfig&) { return v >= 1 && v <= 9; }));
  t.push_back(real(base("robust", "moved_segment_share", "fraction", "(0, 1]",
                        "a segment with at least this share of moved returns is a target in whole"),
                   [](auto& c) -> auto& { return c.robust.detection.segment_share; },
                   [](double v, const MatcherConfig&) { return v > 0.0 && v <= 1.0; }));
  t.push_back(integer(base("robust", "moved_min_run", "beams", ">= 1",
                           "fewest moved returns of a run that splits off a mostly static segment"),
                      [](auto& c) -> auto& { return c.robust.detection.min_run; },
                      [](long long v, const MatcherConfig&) { return v >= 1; }));
  t.push_back(real(base("robust", "moved_min_resolved_beams", "beams of the other scan", ">= 0",
                        "segments narrower than this get no moved evidence (they may fall between the rays)"),
                   [](auto& c) -> auto& { return c.robust.detection.min_resolved_beams; }, nonNegative));
  t.push_back(integer(base("robust", "moved_widen", "beams", "0 to 5", "beams by which a split-off run is widened on each side"),
                      [](auto& c) -> auto& { return c.robust.detection.widen; },
                      [](long long v, const MatcherConfig&) { return v >= 0 && v <= 5; }));
  return t;
}

std::string rangeNote(const Parameter& p) {
  std::string note = "(";
  if (!p.unit.empty()) note += "unit " + p.unit + "; ";
  return note + "range " + p.range + ")";
}

}  // namespace

std::string Parameter::flag() const { return flagName(name); }

std::string Parameter::defaultText() const { return format ? format(MatcherConfig()) : std::string(); }

std::string Parameter::describe() const {
  std::string text = help + (unit.empty() ? "" : " [" + unit + "]");
  if (format) text += "; default " + defaultText();
  return text + "; range " + range;
}

const std::vector<Parameter>& parameterTable() {
  static const std::vector<Parameter> table = [] {
    std::vector<Parameter> all = buildPsm();
    for (auto& p : buildRestoration()) all.push_back(std::move(p));
    for (auto& p : buildRobust()) all.push_back(std::move(p));
    return all;
  }();
  return table;
}

std::vector<const Parameter*> sectionParameters(const std::string& section) {
  std::vector<const Parameter*> out;
  for (const auto& p : parameterTable())
    if (p.section == section) out.push_back(&p);
  return out;
}

const Parameter& findParameter(const std::string& section, const std::string& name) {
  std::string known;
  for (const auto& p : parameterTable()) {
    if (p.section != section) continue;
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  if (known.empty()) throw ParameterError("unknown section '" + section + "' (expected psm, restoration, robust)");
  throw ParameterError("unknown parameter '" + section + "." + name + "' (known: " + known + ")");
}

namespace {

/** Throws for the first parameter out of range, naming where its value came from (`origin`: key -> origin). */
void checkRanges(const MatcherConfig& config, const std::map<std::string, std::string>& origin) {
  // The parameters that were set first: when two disagree (min_range, max_range) the one set is named.
  for (const bool set : {true, false}) {
    for (const auto& p : parameterTable()) {
      const auto where = origin.find(p.key());
      if ((where != origin.end()) != set || p.valid(config)) continue;
      throw ParameterError((set ? where->second : std::string("default")) + ": " + p.key() + " = " +
                           p.format(config) + " is out of range " + rangeNote(p));
    }
  }
}

}  // namespace

void applyAssignments(const std::vector<Assignment>& assignments, MatcherConfig& config) {
  std::map<std::string, std::string> origin;  // key -> where its last value came from
  const auto apply = [&](const Assignment& a) {
    const Parameter* p = nullptr;
    try {
      p = &findParameter(a.section, a.name);
      p->parse(config, a.value);
    } catch (const ParameterError& e) {
      throw ParameterError(a.origin + ": " + (p ? p->key() + ": " + e.what() + " " + rangeNote(*p) : e.what()));
    }
    origin[p->key()] = a.origin;
  };
  const auto isBase = [](const Assignment& a) { return a.section == "psm" && a.name == "settings"; };
  for (const auto& a : assignments)
    if (isBase(a)) apply(a);
  for (const auto& a : assignments)
    if (!isBase(a)) apply(a);
  checkRanges(config, origin);
}

void validateParameters(const MatcherConfig& config) { checkRanges(config, {}); }

MatcherConfig resolveSensorPreset(const MatcherConfig& config) {
  MatcherConfig resolved = config;
  if (config.psm_sensor) {
    const SensorSpec spec = sensorSpec(*config.psm_sensor);
    resolved.psm = resolvePsmConfig(config.psm, spec.geometry, config.psm_sensor);
  }
  return resolved;
}

}  // namespace parameters
}  // namespace polarscan
