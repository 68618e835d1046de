#pragma once

#include <polarscan/slam/scan_deskew.h>

#include "cli_options.h"

namespace polarscan {
namespace apps {

/** \brief Declares `eval --trajectory FILE` (with --relations REL or --keyframes LOG). */
void addTrajectoryEvalOptions(CommandLine& cl);

/** \brief Declares --scan-timing SWEEP,INTERLACE [ms] (default 0,0: every beam at once). */
void addScanTimingOption(CommandLine& cl);

/** \brief The --scan-timing SWEEP,INTERLACE option [ms] of slam, odometry and eval --consistency.
  * \throws UsageError naming the option when it is not two numbers >= 0. */
slam::ScanTiming scanTimingOption(const CommandLine& cl);

/** \brief `eval --trajectory`: the Kümmerle relation metric on all relations (--relations), or ATE and RPE
  * against the GMapping-corrected poses of a Radish keyframe log (--keyframes). Prints a table or JSON. With
  * --consistency LOG and --relations, also the map consistency (slam::mapConsistency) of the trajectory and
  * of the poses the local relations chain to, on the scans of that chain.
  * \return an ExitStatus. \throws UsageError on bad usage or input. */
int runTrajectoryEval(const CommandLine& cl);

}  // namespace apps
}  // namespace polarscan
