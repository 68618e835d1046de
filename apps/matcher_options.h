#pragma once

#include <polarscan/evaluation/method_runner.h>

#include "cli_options.h"

namespace polarscan {
namespace apps {

/** \brief Declares the matcher options shared by `match` and `eval`: --psm-settings, --psm-robust-scale,
  * --psm-restart-condition, --psm-repeat-orientation, --max-range, --sensor. */
void addMatcherOptions(CommandLine& cl);

/** \brief Writes the options of addMatcherOptions into `config`. \throws UsageError naming the option. */
void applyMatcherOptions(const CommandLine& cl, evaluation::MatcherConfig& config);

}  // namespace apps
}  // namespace polarscan
