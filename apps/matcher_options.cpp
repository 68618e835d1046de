#include "matcher_options.h"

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
