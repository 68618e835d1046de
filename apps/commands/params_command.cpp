// `polarscan params`: the resolved PSM, restoration and robust-pipeline parameters as YAML that --config reads
// back (issue 10).
#include <iostream>

#include <polarscan/parameters/parameter_table.h>
#include <polarscan/parameters/yaml_config.h>

#include "cli_options.h"
#include "command_registry.h"
#include "matcher_options.h"

namespace polarscan {
namespace apps {
namespace {

int runParams(const std::vector<std::string>& args) {
  CommandLine cl("params", "[--sensor S] [--config FILE] [--PARAMETER VALUE ...]",
                 "Prints every PSM, restoration and robust-pipeline parameter as YAML, with its unit, range and meaning: the defaults,\n"
                 "changed by --config FILE and the parameter flags as in match, restore and eval. With --sensor the\n"
                 "sensor-dependent 'preset' fields (0) are filled in from that preset. The output, given back as\n"
                 "--config, gives the same results.");
  addMatcherOptions(cl);
  if (!cl.parse(args)) return kExitOk;
  evaluation::MatcherConfig config;
  applyMatcherOptions(cl, config);
  std::cout << parameters::configToYaml(parameters::resolveSensorPreset(config));
  return kExitOk;
}

}  // namespace

POLARSCAN_COMMAND(params, "print the resolved PSM, restoration and robust parameters as YAML (for --config)", runParams);

}  // namespace apps
}  // namespace polarscan
