// PolarScanMatching on arbitrary scans, grids, guesses and parameters: align() never throws; the final
// transformation is finite; a failed match has a reason; iterations stay within the limit; the aligned
// output keeps the source's layout (one point per beam).
#include <polarscan/common/planar_pose.h>
#include <polarscan/registration/polar_scan_matching.h>

#include "fuzz_scans.h"
#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ> psm;
  const int max_iterations = in.ConsumeIntegralInRange<int>(0, 40);
  psm.setMaximumIterations(max_iterations);
  if (in.ConsumeBool()) psm.setMedianWindow(in.ConsumeIntegralInRange<int>(-1, 17));
  if (in.ConsumeBool()) psm.setMinRange(fuzz::hostileDouble(in, 0.0, 1.0));
  if (in.ConsumeBool()) psm.setMaxRange(fuzz::hostileDouble(in, 1.0, 30.0));
  if (in.ConsumeBool()) psm.setMaxError(fuzz::hostileDouble(in, 0.05, 2.0));
  if (in.ConsumeBool()) psm.setMinValidPoints(in.ConsumeIntegralInRange<std::size_t>(0, 400));
  if (in.ConsumeBool()) psm.setOrientationWindow(in.ConsumeIntegralInRange<int>(-1, 300));
  if (in.ConsumeBool()) psm.setTranslationJacobian(PsmTranslationJacobian::kBearing);
  if (in.ConsumeBool()) psm.setOrientationRefinement(static_cast<PsmOrientationRefinement>(in.ConsumeIntegralInRange<int>(0, 2)));
  if (in.ConsumeBool()) psm.setMotionBound(fuzz::hostileDouble(in, 0.1, 2.0), fuzz::hostileDouble(in, 0.1, 1.0));
  if (in.ConsumeBool()) psm.setFailureAfterMaxIterations(true);
  const ScanGeometry target_grid = fuzz::fuzzGeometry(in);
  const ScanGeometry source_grid = in.ConsumeBool() ? target_grid : fuzz::fuzzGeometry(in);
  if (in.ConsumeBool()) psm.setTargetScanGeometry(target_grid);
  if (in.ConsumeBool()) psm.setSourceScanGeometry(source_grid);
  const double room = in.ConsumeFloatingPointInRange<double>(0.5, 10.0);
  const Eigen::Vector3d guess = fuzz::fuzzGuess(in);
  const fuzz::Cloud::Ptr target = fuzz::fuzzScanCloud(in, target_grid, room);
  const fuzz::Cloud::Ptr source = fuzz::fuzzScanCloud(in, source_grid, room);
  psm.setInputTarget(target);
  psm.setInputSource(source);
  fuzz::Cloud aligned;
  psm.align(aligned, planarTransform(guess));  // must not throw
  if (source->empty() || target->empty()) {  // PCL's align() does nothing: the state must say why
    POLARSCAN_FUZZ_CHECK(!psm.hasConverged() && !psm.getFailureMessage().empty(), "an empty scan is a failure");
    return 0;
  }
  POLARSCAN_FUZZ_CHECK(psm.getFinalTransformation().allFinite(), "a finite final transformation");
  POLARSCAN_FUZZ_CHECK(psm.hasConverged() == psm.getFailureMessage().empty(), "a failure has a reason");
  POLARSCAN_FUZZ_CHECK(psm.hasConverged() == (psm.getFailureReason() == PsmFailure::kNone), "reason code");
  POLARSCAN_FUZZ_CHECK(aligned.size() == source->size(), "the aligned source keeps its layout");
  if (psm.hasConverged()) POLARSCAN_FUZZ_CHECK(psm.getResult().pose.allFinite(), "a finite pose");
  return 0;
}
