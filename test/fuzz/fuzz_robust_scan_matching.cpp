// RobustScanMatching (PSM inside, removing or restoring what moved) on arbitrary scans, guesses and
// parameters: align() never throws, the final transformation is finite, a failure has a reason, and the
// cleaned scans keep one point per beam.
#include <polarscan/common/planar_pose.h>
#include <polarscan/robust/robust_scan_matching.h>

#include <pcl/console/print.h>

#include "fuzz_scans.h"
#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);
  (void)quiet;
  FuzzedDataProvider in(data, size);
  RobustScanMatching<pcl::PointXYZ, pcl::PointXYZ> robust;
  robust.setTargetHandling(in.ConsumeBool() ? MovedTargetHandling::kRemove : MovedTargetHandling::kRestore);
  robust.setInterpolation(static_cast<Interpolation>(in.ConsumeIntegralInRange<int>(0, 3)));
  robust.setMaxRounds(in.ConsumeIntegralInRange<int>(0, 11));
  const ScanGeometry grid = fuzz::fuzzGeometry(in);
  if (in.ConsumeBool()) robust.setTargetScanGeometry(grid);
  if (in.ConsumeBool()) robust.setSourceScanGeometry(grid);
  const double room = in.ConsumeFloatingPointInRange<double>(0.5, 10.0);
  const Eigen::Vector3d guess = fuzz::fuzzGuess(in);
  const fuzz::Cloud::Ptr target = fuzz::fuzzScanCloud(in, grid, room);
  const fuzz::Cloud::Ptr source = fuzz::fuzzScanCloud(in, grid, room);
  robust.setInputTarget(target);
  robust.setInputSource(source);
  fuzz::Cloud aligned;
  robust.align(aligned, planarTransform(guess));  // must not throw
  if (source->empty() || target->empty()) {  // PCL's align() does nothing: the state must say why
    POLARSCAN_FUZZ_CHECK(!robust.hasConverged() && !robust.getFailureMessage().empty(), "an empty scan is a failure");
    return 0;
  }
  POLARSCAN_FUZZ_CHECK(robust.getFinalTransformation().allFinite(), "a finite final transformation");
  POLARSCAN_FUZZ_CHECK(robust.hasConverged() == robust.getFailureMessage().empty(), "a failure has a reason");
  POLARSCAN_FUZZ_CHECK(robust.getCovariance().allFinite(), "a finite covariance");
  if (robust.getRematchCount() > 0) {
    POLARSCAN_FUZZ_CHECK(robust.getCleanedTarget().height == 1, "cleaned target: one row");
    POLARSCAN_FUZZ_CHECK(robust.getCleanedSource().height == 1, "cleaned source: one row");
  }
  return 0;
}
