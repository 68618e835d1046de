#pragma once

#include "cli_options.h"

namespace polarscan {
namespace apps {

/** \brief Declares `eval --trajectory FILE` (with --relations REL or --keyframes LOG). */
void addTrajectoryEvalOptions(CommandLine& cl);

/** \brief `eval --trajectory`: the Kümmerle relation metric on all relations (--relations), or ATE and RPE
  * against the GMapping-corrected poses of a Radish keyframe log (--keyframes). Prints a table or JSON. With
  * --consistency LOG and --relations, also the map consistency (slam::mapConsistency) of the trajectory and
  * of the poses the local relations chain to, on the scans of that chain.
  * \return an ExitStatus. \throws UsageError on bad usage or input. */
int runTrajectoryEval(const CommandLine& cl);

}  // namespace apps
}  // namespace polarscan
