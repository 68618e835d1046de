#include "matcher_options.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace po = boost::program_options;

namespace polarscan {
namespace apps {

void addMatcherOptions(CommandLine& cl) {
  cl.options()
      ("psm-settings", po::value<std::string>()->default_value("polarscan"),
       "polarscan (robust weights, no range cap, restarts) | reference (Diosi's PSM: 10/7 m caps, fixed "
       "weights, Eq. 4 rows, alternating orientation search)")
      ("psm-robust-scale", po::value<double>(),
       "PSM robust re-weighting factor k (C = (k * 1.4826 median|dr|)^2, at least 5 cm); 0 = the reference's "
       "fixed weights (default 3)")
      ("psm-restart-condition", po::value<double>(),
       "PSM restarts along the weak direction below this translation condition, [0, 1); 0 = never (default 0.1)")
      ("psm-repeat-orientation", po::value<bool>(),
       "PSM repeats the whole-beam orientation search every other iteration (the reference's schedule); "
       "default false")
      ("max-motion", po::value<std::string>(),
       "PSM motion prior M,R: a match ending more than M metres or R radians from its guess fails and the "
       "guess stands (default: no bound)")
      ("max-range", po::value<std::string>(),
       "PSM range cap [m]: a number > 0.1, 'none' (the default: every return the sensor saw) or 'reference' "
       "(the reference implementation's 10 m LMS200 / 7 m UTM-30LX / 5.3 m URG-04LX)")
      ("sensor", po::value<std::string>(),
       "PSM sensor preset (search windows, min_valid_points): lms200, lms200-361, urg04lx, utm30lx, utm30lx-181; "
       "default: the preset that fits the reference scan's grid");
}

void applyMatcherOptions(const CommandLine& cl, evaluation::MatcherConfig& config) {
  const std::string settings = cl.get<std::string>("psm-settings");
  requireChoice(settings, {"polarscan", "reference"}, "--psm-settings");
  if (settings == "reference") config.psm = referencePsmConfig();
  PsmMatchingConfig& m = config.psm.matching;
  if (cl.has("psm-robust-scale")) m.robust_scale_factor = cl.get<double>("psm-robust-scale");
  if (cl.has("psm-restart-condition")) m.restart_condition = cl.get<double>("psm-restart-condition");
  if (cl.has("psm-repeat-orientation")) m.repeat_orientation_search = cl.get<bool>("psm-repeat-orientation");
  if (cl.has("max-motion")) {
    const std::vector<std::string> parts = splitList(cl.get<std::string>("max-motion"));
    try {
      if (parts.size() != 2) throw std::invalid_argument("two values");
      m.max_motion_translation = std::stod(parts[0]);
      m.max_motion_rotation = std::stod(parts[1]);
    } catch (const std::exception&) {
      throw UsageError("--max-motion '" + cl.get<std::string>("max-motion") + "': expected M,R (metres, radians)");
    }
  }
  if (cl.has("max-range")) {
    const std::string text = cl.get<std::string>("max-range");
    PsmPreprocessingConfig& p = config.psm.preprocessing;
    if (text == "reference") {
      p.reference_range_cap = true;
    } else if (text == "none") {
      p.range_max = std::numeric_limits<double>::infinity();
    } else {
      std::size_t used = 0;
      double value = std::nan("");
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || !(value > p.range_min))
        throw UsageError("--max-range '" + text + "': expected a range in metres > " + std::to_string(p.range_min) +
                         ", 'none' or 'reference'");
      p.range_max = value;
    }
  }
  try {
    PsmConfig resolved = config.psm;
    if (!(resolved.preprocessing.range_max > 0.0)) resolved.preprocessing.range_max = 1.0e9;
    resolved.matching.min_valid_points = std::max<std::size_t>(resolved.matching.min_valid_points, 3);
    resolved.matching.orientation_window = std::max(resolved.matching.orientation_window, 1);
    resolved.matching.orientation_refine_window = std::max(resolved.matching.orientation_refine_window, 1);
    validatePsmConfig(resolved);  // the "preset" fields are filled per scan; the rest is checked here
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--psm-*: ") + e.what());
  }
  if (cl.has("sensor")) {
    try {
      config.psm_sensor = parseSensorModel(cl.get<std::string>("sensor"));
    } catch (const std::exception& e) {
      throw UsageError(std::string("--sensor: ") + e.what());
    }
  }
}

}  // namespace apps
}  // namespace polarscan
