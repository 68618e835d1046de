#include "matcher_options.h"

#include <algorithm>

#include <polarscan/parameters/parameter_table.h>
#include <polarscan/parameters/yaml_config.h>

namespace po = boost::program_options;

namespace polarscan {
namespace apps {

void addMatcherOptions(CommandLine& cl, const std::vector<std::string>& exclude) {
  cl.options()("config", po::value<std::string>(),
               "YAML parameter file (sections psm:, restoration:, robust:; `polarscan params` writes one); flags win over it");
  for (const auto& p : parameters::parameterTable()) {
    if (std::find(exclude.begin(), exclude.end(), p.name) != exclude.end()) continue;
    const std::string help = (p.section == "psm" ? "PSM " : p.section == "robust" ? "robust pipeline " : "restoration ") +
                             p.describe();
    cl.options()(p.flag().c_str(), po::value<std::string>(), help.c_str());
    if (!p.alias.empty()) cl.options()(p.alias.c_str(), po::value<std::string>(), ("same as --" + p.flag()).c_str());
  }
  cl.options()("max-motion", po::value<std::string>(),
               "PSM motion prior M,R: --motion-bound-translation M --motion-bound-rotation R [m, rad]");
}

void applyMatcherOptions(const CommandLine& cl, evaluation::MatcherConfig& config) {
  std::vector<parameters::Assignment> assignments;
  try {
    if (cl.has("config")) {
      const std::string path = cl.get<std::string>("config");
      requireInputFile(path, "--config");
      assignments = parameters::readYamlAssignments(path);
    }
    for (const auto& p : parameters::parameterTable()) {
      for (const std::string& flag : {p.alias, p.flag()}) {
        if (!flag.empty() && cl.has(flag)) assignments.push_back({p.section, p.name, cl.get<std::string>(flag), "--" + flag});
      }
    }
    if (cl.has("max-motion")) {
      const std::string text = cl.get<std::string>("max-motion");
      const std::vector<std::string> parts = splitList(text);
      if (parts.size() != 2 || text.back() == ',')
        throw UsageError("--max-motion '" + text + "': expected M,R (metres, radians)");
      assignments.push_back({"psm", "motion_bound_translation", parts[0], "--max-motion"});
      assignments.push_back({"psm", "motion_bound_rotation", parts[1], "--max-motion"});
    }
    parameters::applyAssignments(assignments, config);
  } catch (const parameters::ParameterError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace apps
}  // namespace polarscan
