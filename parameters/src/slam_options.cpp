#include <polarscan/parameters/slam_options.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace polarscan {
namespace parameters {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

/** Exactly `count` comma-separated numbers. */
std::vector<double> parseNumbers(const std::string& text, std::size_t count) {
  std::vector<double> values;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parseReal(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count) throw ParameterError(std::to_string(values.size()) + " numbers");
  return values;
}

std::size_t parseCount(const std::string& text) {
  const long long value = parseInteger(text);
  if (value < 0) throw ParameterError("negative");
  return static_cast<std::size_t>(value);
}

/** The options in --help order: the front end's (the wide basin's among them), the map's, then the loop closure
  * search's (`slam` only). */
std::vector<SlamOption> buildOptions() {
  using Settings = SlamSettings;
  using Text = const std::string&;
  constexpr bool kClosures = true;
  constexpr bool kSwitch = true;
  return {
      {"matcher", "psm, psm+moved or psm+linear+moved",
       "psm | psm+moved (the robust pipeline: remove what moved, rematch) | psm+linear+moved (restore it, linear "
       "interpolation)",
       "psm",
       [](Settings& s, Text v) {
         if (v != "psm" && v != "psm+moved" && v != "psm+linear+moved") throw ParameterError("unknown matcher");
         slam::ScanMatcherConfig& m = s.slam.odometry.matcher;
         m.robust = v != "psm";
         m.robust_config.handling = v == "psm+linear+moved" ? MovedTargetHandling::kRestore : MovedTargetHandling::kRemove;
         if (v == "psm+linear+moved") m.robust_config.restoration.interpolation = Interpolation::kLinear;
       }},
      {"keyframe_distance", "a number [m]", "new keyframe after this distance [m]", "0.3",
       [](Settings& s, Text v) { s.slam.odometry.keyframe_distance = parseReal(v); }},
      {"keyframe_angle", "a number [deg]", "new keyframe after this turn [deg]", "10",
       [](Settings& s, Text v) { s.slam.odometry.keyframe_angle = parseReal(v) * kDegToRad; }},
      {"odometry_noise", "T,TM,R,RR (four numbers)",
       "wheel odometry noise T,TM,R,RR: sigma_t = T + TM * distance [m], sigma_theta = R [deg] + RR * turn (fused "
       "with each match within a 3-dof chi^2 gate of 11.34)",
       "0.005,0.02,1,0.1",
       [](Settings& s, Text v) {
         const std::vector<double> n = parseNumbers(v, 4);
         slam::OdometryConfig& o = s.slam.odometry;
         o.odometry_sigma_translation = n[0];
         o.odometry_sigma_per_metre = n[1];
         o.odometry_sigma_rotation = n[2] * kDegToRad;
         o.odometry_sigma_per_radian = n[3];
       }},
      {"no_odometry_fusion", "true or false", "use the log's odometry as motion prior only, never fuse it", "false",
       [](Settings& s, Text v) { s.slam.odometry.fuse_odometry = !parseBool(v); }, !kClosures, kSwitch},
      {"match_outlier_gate", "a number [chi^2]",
       "a match whose translation is farther than this from the odometry's and from constant velocity's is "
       "outvoted and the odometry stands [chi^2, 2 dof]; inf: never",
       "5.99", [](Settings& s, Text v) { s.slam.odometry.match_outlier_gate = parseReal(v); }},
      {"refine_keyframes", "a count >= 0 [keyframes]",
       "refine every match against a local map of this many keyframes (point-to-line; 0: PSM alone)", "5",
       [](Settings& s, Text v) { s.slam.odometry.refinement_keyframes = parseCount(v); }},
      {"no_wide_basin", "true or false",
       "start PSM from the motion prior, without the correlative search against the last keyframes", "false",
       [](Settings& s, Text v) { s.slam.odometry.wide_basin.enabled = !parseBool(v); }, !kClosures, kSwitch},
      {"no_map_fallback", "true or false",
       "where PSM fails from every prior, leave the scan at the prior instead of placing it on the map (the wide "
       "basin's pose, refined against the local map)",
       "false", [](Settings& s, Text v) { s.slam.odometry.wide_basin.map_fallback = !parseBool(v); }, !kClosures, kSwitch},
      {"no_noise_scale", "true or false",
       "keep the odometry's and constant velocity's noise models as configured, instead of scaling them online "
       "to their errors against the matches",
       "false", [](Settings& s, Text v) { s.slam.odometry.noise_scale.enabled = !parseBool(v); }, !kClosures, kSwitch},
      {"wide_basin_vote", "a number [fraction]",
       "a match that agrees with the wide basin's pose is not outvoted by the odometry and constant velocity "
       "where it scores this much more on the map than the motion prior [fraction]; inf: never",
       formatDouble(slam::WideBasinConfig().vote_margin),
       [](Settings& s, Text v) { s.slam.odometry.wide_basin.vote_margin = parseReal(v); }},
      {"dispute_margin", "a number [fraction]",
       "a match the odometry disputes (outside its fusion gate) stands only where it scores this much more on the "
       "map than the odometry's pose; otherwise the odometry stands [fraction]; inf: the odometry always wins",
       formatDouble(slam::WideBasinConfig().dispute_margin),
       [](Settings& s, Text v) { s.slam.odometry.wide_basin.dispute_margin = parseReal(v); }},
      {"wide_basin_penalty", "a number [1/m^2]",
       "the wide basin's score loses this per squared metre from the motion prior, so that along a corridor "
       "the prior's pose wins [1/m^2]",
       formatDouble(slam::WideBasinConfig::defaultMatcher().translation_penalty),
       [](Settings& s, Text v) { s.slam.odometry.wide_basin.matcher.translation_penalty = parseReal(v); }},
      {"scan_timing", "SWEEP,INTERLACE (two numbers >= 0) [ms]",
       "SWEEP,INTERLACE [ms]: first-to-last beam time of a sweep and the odd beams' delay (SICK LMS200 at 0.5 deg: "
       "6.67,13.33), to deskew the returns with the sensor's velocity",
       "0,0",
       [](Settings& s, Text v) {
         const std::vector<double> ms = parseNumbers(v, 2);
         slam::ScanTiming& timing = s.slam.odometry.timing;
         timing.sweep_duration = ms[0] * 1e-3;
         timing.interlace_delay = ms[1] * 1e-3;
         timing.validate();
       }},
      {"map_resolution", "a number [m]", "occupancy grid cell [m]", "0.05",
       [](Settings& s, Text v) { s.map.resolution = parseReal(v); }},
      {"reference_map", "true or false",
       "slam: also draw reference_map.{pgm,yaml,png,svg} from the log's reference poses (a keyframe log's "
       "GMapping-corrected poses), with the same grid writer",
       "false", [](Settings& s, Text v) { s.reference_map = parseBool(v); }, !kClosures, kSwitch},
      {"search_radius", "a number [m]", "loop candidates within this distance (+3 sigma) [m]", "2",
       [](Settings& s, Text v) {
         slam::LoopClosureConfig& c = s.slam.loop_closure;
         c.search_radius = parseReal(v);
         c.max_search_radius = std::max(c.max_search_radius, c.search_radius);
       },
       kClosures},
      {"closure_search_sigma", "a number [m]",
       "above this uncertainty of a loop candidate [m], search it by branch and bound over its submap "
       "(a window of at least +-7 m / +-30 deg) before PSM verifies; inf: PSM from the graph's guess only",
       formatDouble(slam::LoopClosureConfig().guess_search_sigma),
       [](Settings& s, Text v) { s.slam.loop_closure.guess_search_sigma = parseReal(v); }, kClosures},
      {"max_candidates", "a count >= 0", "loop candidates verified per keyframe", "5",
       [](Settings& s, Text v) { s.slam.loop_closure.max_candidates = parseCount(v); }, kClosures},
  };
}

const std::vector<SlamOption>& allOptions() {
  static const std::vector<SlamOption> options = buildOptions();
  return options;
}

}  // namespace

std::string SlamOption::describe() const {
  return is_switch ? help : help + "; default " + default_text;
}

std::vector<const SlamOption*> slamOptions(bool closures) {
  std::vector<const SlamOption*> out;
  for (const auto& o : allOptions())
    if (closures || !o.closures_only) out.push_back(&o);
  return out;
}

const SlamOption& findSlamOption(const std::string& name) {
  std::string known;
  for (const auto& o : allOptions()) {
    if (o.name == name) return o;
    known += (known.empty() ? "" : ", ") + o.name;
  }
  throw ParameterError("unknown option '" + name + "' (known: " + known + ")");
}

SlamSettings slamSettings(const evaluation::MatcherConfig& matcher, const std::vector<Assignment>& options,
                          bool closures) {
  const std::vector<const SlamOption*> known = slamOptions(closures);
  std::map<std::string, const Assignment*> given;  // option name -> its last assignment
  for (const Assignment& a : options) {
    if (std::none_of(known.begin(), known.end(), [&](const SlamOption* o) { return o->name == a.name; })) {
      std::string names;
      for (const SlamOption* o : known) names += (names.empty() ? "" : ", ") + o->name;
      throw ParameterError(a.origin + ": unknown option '" + a.name + "' of `polarscan " +
                           (closures ? "slam" : "odometry") + "` (known: " + names + ")");
    }
    given[a.name] = &a;
  }

  SlamSettings s;
  slam::ScanMatcherConfig& m = s.slam.odometry.matcher;
  m.psm = matcher.psm;
  m.sensor = matcher.psm_sensor;
  m.robust_config = matcher.robust;
  m.robust_config.restoration = matcher.restoration;
  for (const SlamOption* o : known) {
    const auto g = given.find(o->name);
    const std::string& text = g == given.end() ? o->default_text : g->second->value;
    try {
      o->parse(s, text);
    } catch (const std::exception&) {
      const std::string origin = g == given.end() ? "default of " + o->name : g->second->origin;
      throw ParameterError(origin + ": '" + text + "' is not " + o->expected);
    }
  }
  s.slam.loop_closures = closures;
  s.slam.loop_closure.matcher = m;
  s.slam.validate();
  s.map.validate();
  return s;
}

}  // namespace parameters
}  // namespace polarscan
