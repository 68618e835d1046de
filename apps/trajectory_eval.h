#pragma once

#include "cli_options.h"

namespace polarscan {
namespace apps {

/** \brief Declares `eval --trajectory FILE` (with --relations REL or --keyframes LOG). */
void addTrajectoryEvalOptions(CommandLine& cl);

/** \brief `eval --trajectory`: the Kümmerle relation metric on all relations (--relations), or ATE and RPE
  * against the GMapping-corrected poses of a Radish keyframe log (--keyframes). Prints a table or JSON.
  * \return an ExitStatus. \throws UsageError on bad usage or input. */
int runTrajectoryEval(const CommandLine& cl);

}  // namespace apps
}  // namespace polarscan
