// ScanRestoration on arbitrary ranges, grids and parameters: filter() never throws (PCL's policy); the
// output is one point per beam of the scan's grid, or empty with the reason; restored points are finite.
#include <polarscan/filters/scan_restoration.h>

#include <pcl/console/print.h>

#include "fuzz_scans.h"
#include "fuzz_support.h"

using namespace polarscan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);
  (void)quiet;
  FuzzedDataProvider in(data, size);
  ScanRestoration<pcl::PointXYZ> filter;
  filter.setInterpolation(static_cast<Interpolation>(in.ConsumeIntegralInRange<int>(0, 3)));
  filter.setSegmentation(in.ConsumeBool() ? SegmentationMethod::kAdaptiveBreakpoint : SegmentationMethod::kDistance);
  if (in.ConsumeBool()) filter.setBreakpointAngle(fuzz::hostileDouble(in, 0.05, 1.5));
  if (in.ConsumeBool()) filter.setRangeNoise(fuzz::hostileDouble(in, 0.0, 0.1));
  if (in.ConsumeBool()) filter.setBreakpointDistance(fuzz::hostileDouble(in, 0.01, 1.0));
  if (in.ConsumeBool()) filter.setLengthTolerance(fuzz::hostileDouble(in, 0.001, 0.1));
  if (in.ConsumeBool()) filter.setTargetSizeBounds(fuzz::hostileDouble(in, 0.0, 0.1), fuzz::hostileDouble(in, 0.0, 0.3));
  if (in.ConsumeBool()) filter.setGradientThreshold(fuzz::hostileDouble(in, 0.1, M_PI));
  if (in.ConsumeBool()) filter.setMaxChainClosure(fuzz::hostileDouble(in, 0.1, 2.0));
  filter.setResampleToBearingGrid(in.ConsumeBool());
  const ScanGeometry geometry = fuzz::fuzzGeometry(in);
  const bool given_grid = in.ConsumeBool() && geometry.isValid();
  if (given_grid) filter.setScanGeometry(geometry);
  const fuzz::Cloud::Ptr cloud = fuzz::fuzzScanCloud(in, geometry, in.ConsumeFloatingPointInRange<double>(0.5, 10.0));
  filter.setInputCloud(cloud);
  fuzz::Cloud out;
  filter.filter(out);  // must not throw
  if (!filter.getFailureMessage().empty()) {
    POLARSCAN_FUZZ_CHECK(out.empty() && out.width == 0, "a failure gives an empty output");
    return 0;
  }
  const auto& restored = filter.getDiagnostics().restored;
  if (restored.empty()) {  // fewer than 3 returns and no grid: passed through
    POLARSCAN_FUZZ_CHECK(!given_grid && out.size() == cloud->size(), "pass-through keeps the cloud");
    return 0;
  }
  fuzz::checkBeamLayout(out, restored.size());
  if (given_grid) POLARSCAN_FUZZ_CHECK(restored.size() == geometry.beam_count, "the set grid's beams");
  for (std::size_t i = 0; i < restored.size() && i < out.size(); ++i)
    if (restored[i]) POLARSCAN_FUZZ_CHECK(std::isfinite(out[i].x) && std::isfinite(out[i].y), "restored points are finite");
  return 0;
}
