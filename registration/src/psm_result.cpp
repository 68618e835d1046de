#include <polarscan/registration/psm_result.h>

namespace polarscan {

const char* psmFailureName(PsmFailure failure) {
  switch (failure) {
    case PsmFailure::kNone: return "none";
    case PsmFailure::kInvalidInput: return "invalid-input";
    case PsmFailure::kTooFewValidBearings: return "too-few-valid-bearings";
    case PsmFailure::kSingularTranslation: return "singular-translation";
    case PsmFailure::kNoOrientationOverlap: return "no-orientation-overlap";
    case PsmFailure::kDiverged: return "diverged";
    case PsmFailure::kMaxIterations: return "max-iterations";
    case PsmFailure::kOutsideMotionBound: return "outside-motion-bound";
    case PsmFailure::kAmbiguousOrientation: return "ambiguous-orientation";
  }
  return "unknown";
}

}  // namespace polarscan
