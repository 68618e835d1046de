#pragma once

#include <string>
#include <vector>

#include <polarscan/evaluation/method_runner.h>

#include "cli_options.h"

namespace polarscan {
namespace apps {

/** \brief Declares `--config FILE` and one flag per PSM, restoration and robust-pipeline parameter (parameters/
  * parameter_table.h: --max-range, --sensor, --breakpoint-angle, ...), their older spellings (--psm-settings,
  * --psm-robust-scale, --c1, ...) and --max-motion M,R; the parameters named in `exclude` get no flag. */
void addMatcherOptions(CommandLine& cl, const std::vector<std::string>& exclude = {});

/** \brief Writes --config, then the flags (a flag wins over the file) into `config`.
  * \throws UsageError naming the flag or FILE:LINE, the key, its unit and its range. */
void applyMatcherOptions(const CommandLine& cl, evaluation::MatcherConfig& config);

}  // namespace apps
}  // namespace polarscan
