// The whole MIT CSAIL log (1988 scans at 361 beams; ../shared/data or $POLARSCAN_SHARED_DATA, else the
// bundled 60-scan extract) through polarscan::slam: keyframe odometry alone, and SLAM with loop closures,
// the time of matching, loop search and optimisation reported separately (counters, seconds per run). PCL's
// ICP (defaults, NaN-free clouds) matches the same consecutive scans in the same run: the ratio is ICP's
// time per scan against the odometry's (CPU time: the machine is shared).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <pcl/registration/icp.h>

#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/slam.h>

#include "median_reporter.h"
#include "pair_clouds.h"

namespace {

using polarscan::bench::Cloud;

const polarscan::slam::ScanLog& mitLog() {
  static const polarscan::slam::ScanLog log = [] {
    const char* env = std::getenv("POLARSCAN_SHARED_DATA");
    const std::string shared = std::string(env ? env : POLARSCAN_SHARED_DATA_DIR) + "/mit-csail/mit-csail_FLASER.clf";
    const std::string path = std::filesystem::exists(shared)
                                 ? shared
                                 : std::string(POLARSCAN_DATA_DIR) + "/mit-csail/mit-csail_extract.clf";
    std::cerr << "slam_bench: " << path << "\n";
    return polarscan::slam::readCarmenScans(path);
  }();
  return log;
}

void run(benchmark::State& state, bool closures) {
  const auto& log = mitLog();
  polarscan::slam::SlamTiming total;
  std::size_t closures_found = 0;
  for (auto _ : state) {
    polarscan::slam::SlamConfig config;
    config.loop_closures = closures;
    // The log's SICK LMS200 at 0.5 deg, as scripts/slam-main-job.sh runs it: interlaced, deskewed.
    config.odometry.timing = polarscan::slam::ScanTiming{6.67e-3, 13.33e-3};
    polarscan::slam::Slam slam(config);
    slam.setOrigin(log.origin);
    for (const auto& s : log.scans) slam.add(s.frame);
    slam.finish();
    total.matching += slam.timing().matching;
    total.loop_search += slam.timing().loop_search;
    total.optimization += slam.timing().optimization;
    closures_found = slam.closures().size();
    benchmark::DoNotOptimize(slam.trajectory().back());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["scans"] = static_cast<double>(log.scans.size());
  state.counters["matching_s"] = total.matching / n;
  state.counters["loop_search_s"] = total.loop_search / n;
  state.counters["optimisation_s"] = total.optimization / n;
  state.counters["closures"] = static_cast<double>(closures_found);
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(log.scans.size()) * n,
                                                     benchmark::Counter::kIsRate);
}

void BM_Odometry(benchmark::State& state) { run(state, false); }
void BM_Slam(benchmark::State& state) { run(state, true); }

/** ICP on consecutive scans of the log from the odometry guess, one match per iteration. */
void BM_IcpConsecutive(benchmark::State& state) {
  const auto& log = mitLog();
  std::vector<polarscan::bench::PairClouds> pairs;
  for (std::size_t i = 1; i < log.scans.size() && pairs.size() < 200; i += 10)
    pairs.push_back(polarscan::bench::pairClouds(log.scans[i - 1].frame.scan, log.scans[i].frame.scan));
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;  // PCL defaults
  polarscan::bench::alignDenseInTurn(state, icp, pairs);
}

BENCHMARK(BM_Odometry)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Slam)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_IcpConsecutive)->Unit(benchmark::kMicrosecond)->Repetitions(3);

class SummaryReporter : public polarscan::bench::MedianReporter {
 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double scans = static_cast<double>(mitLog().scans.size());
    const double odometry = median("BM_Odometry/"), slam = median("BM_Slam/");  // [ms]
    const double icp = median("BM_IcpConsecutive/");                                              // [us]
    std::cout << "\nSummary (median CPU time, " << scans << " scans):\n"
              << "  odometry " << odometry << " ms (" << 1000.0 * scans / std::max(odometry, 1e-9) << " scans/s), "
              << "slam " << slam << " ms\n"
              << "  ICP per consecutive pair " << icp << " us; ICP / odometry per scan = "
              << icp / std::max(1e-9, 1000.0 * odometry / scans) << "x\n";
  }
};

}  // namespace

int main(int argc, char** argv) { return polarscan::bench::runBenchmarks<SummaryReporter>(argc, argv); }
