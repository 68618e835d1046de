#pragma once

#include <string>
#include <vector>

#include <polarscan/filters/interpolation.h>
#include <polarscan/filters/restoration_targets.h>

namespace polarscan {

/** \brief What happened to one run of consecutive target beams. */
enum class RunOutcome {
  kRestored,          ///< interpolated between beams first-1 and last+1
  kNoLeftNeighbour,   ///< left unchanged: beam first-1 is missing (first beam) or has no return
  kNoRightNeighbour,  ///< left unchanged: beam last+1 is missing (last beam) or has no return
  /** left unchanged: the restored surface would pass in front of measured points of the run (by more
    * than 3 sigma along their bearings), so they were not seen through an occluder and the run does not
    * hide a static surface (a stretch of wall between two corners, a far wall seen through a gap) */
  kNotOccluding,
};

/** \brief "restored", "no-left-neighbour", "no-right-neighbour", "not-occluding". */
const char* toString(RunOutcome outcome);

/** \brief A maximal run of consecutive target beams (adjacent targets are merged into one run, so
  * no target is ever anchored on another target). */
struct RestorationRun {
  std::size_t first = 0;
  std::size_t last = 0;
  RunOutcome outcome = RunOutcome::kRestored;
  /** \brief Interpolation used and chain closure error; meaningful when outcome == kRestored. */
  RunRestoration restoration;
};

/** \brief Everything the filter computed for the last scan, to inspect and plot. */
struct RestorationDiagnostics {
  ScanSegmentation segmentation;           ///< segments and breakpoints (Section 3.1)
  CurvatureFunction curvature;             ///< v_i, g_i, theta_i (Section 3.2)
  std::vector<RestorationTarget> targets;  ///< target index ranges and their reason (Section 3.3)
  std::vector<RestorationRun> runs;        ///< what was restored (Section 3.4)
  /** \brief Per beam: 1 when the output point is a restored one. */
  std::vector<std::uint8_t> restored;
  /** \brief Empty, or why the scan was passed through unchanged (e.g. too few returns). */
  std::string note;

  /** \brief Empties everything, keeping the capacity. */
  void clear();
};

}  // namespace polarscan
