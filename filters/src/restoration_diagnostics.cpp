#include <polarscan/filters/restoration_diagnostics.h>

namespace polarscan {

const char* toString(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kRestored: return "restored";
    case RunOutcome::kNoLeftNeighbour: return "no-left-neighbour";
    case RunOutcome::kNoRightNeighbour: return "no-right-neighbour";
    case RunOutcome::kNotOccluding: return "not-occluding";
  }
  return "unknown";
}

void RestorationDiagnostics::clear() {
  segmentation.segments.clear();
  segmentation.breakpoint.clear();
  segmentation.segment_index.clear();
  curvature.maximum_length.clear();
  curvature.value.clear();
  curvature.gradient.clear();
  curvature.arc_length.clear();
  targets.clear();
  runs.clear();
  restored.clear();
  note.clear();
}

}  // namespace polarscan
