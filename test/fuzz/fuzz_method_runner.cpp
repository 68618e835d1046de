// The evaluation's method runner, i.e. every matcher pipeline of `polarscan eval` and `match`: PSM, ICP,
// ICP 2D and NDT 2D, each with or without restoration (paper targets or +moved). match() never throws;
// the pose is finite; a failed match has a reason.
#include <polarscan/evaluation/method_runner.h>

#include <pcl/console/print.h>

#include "fuzz_scans.h"
#include "fuzz_support.h"

using namespace polarscan;

namespace {

const char* const kMethods[] = {"psm",        "psm+linear",  "psm+nearest", "psm+polynomial", "psm+cartesian",
                                "psm+moved",  "psm+linear+moved", "icp",    "icp+linear",     "icp2d",
                                "ndt2d",      "icp+moved"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);
  (void)quiet;
  FuzzedDataProvider in(data, size);
  const char* name = kMethods[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kMethods) - 1)];
  evaluation::Method method;
  try {
    method = evaluation::parseMethod(name);
  } catch (const evaluation::MethodError&) {
    return 0;  // not in this build
  }
  evaluation::MatcherConfig config;
  config.icp.max_iterations = in.ConsumeIntegralInRange<int>(1, 20);
  config.ndt2d.max_iterations = in.ConsumeIntegralInRange<int>(1, 20);
  config.psm.matching.max_iterations = in.ConsumeIntegralInRange<int>(1, 40);
  std::unique_ptr<evaluation::MethodRunner> runner;
  try {
    runner = std::make_unique<evaluation::MethodRunner>(method, config);
  } catch (const evaluation::MethodError&) {
    return 0;
  }
  // Grids of up to 180 beams: ICP's kd-tree and NDT's grid are the costly part here, not the grid size.
  ScanGeometry grid = fuzz::fuzzGeometry(in);
  grid.beam_count = std::min<std::size_t>(grid.beam_count, 180);
  const double room = in.ConsumeFloatingPointInRange<double>(0.5, 10.0);
  const Eigen::Vector3d guess = fuzz::fuzzGuess(in);
  const fuzz::Cloud::Ptr reference = fuzz::fuzzScanCloud(in, grid, room);
  const fuzz::Cloud::Ptr current = fuzz::fuzzScanCloud(in, grid, room);
  const evaluation::MatchOutcome outcome = runner->match(*reference, *current, guess);  // must not throw
  POLARSCAN_FUZZ_CHECK(outcome.pose.allFinite(), "a finite pose (the guess, or zero, when the match failed)");
  POLARSCAN_FUZZ_CHECK(outcome.converged == outcome.reason.empty(), "a failure has a reason");
  return 0;
}
