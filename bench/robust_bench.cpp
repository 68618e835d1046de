// The robust pipeline (match, detect what moved in both scans, remove or restore it, rematch) against one
// PSM match and PCL's ICP on the same simulated dynamic pairs (issue 7: the pipeline <= 2.5x one PSM
// match; detecting and restoring one scan <= 10 % of one PSM match).
//
// Pairs: the first 20 dynamic pairs (corridor, office, hall, junction; walkers and doors) of
// `polarscan simulate --seed 1` at 181 beams over 180 deg and 1081 over 270 deg, matched from a zero
// guess. Every match sets a new target. The summary gives median CPU times (the machine is shared) and
// the ratios measured in this run.
#include <benchmark/benchmark.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <pcl/filters/filter.h>
#include <pcl/registration/icp.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restorer.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/moved_returns.h>
#include <polarscan/robust/robust_scan_matching.h>
#include <polarscan/simulation/pair_generator.h>

#include "median_reporter.h"
#include "pair_clouds.h"

namespace {

using namespace polarscan;
using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

using Pair = bench::PairClouds;

const std::vector<Pair>& pairs(int beams) {
  static std::map<int, std::vector<Pair>> cache;
  auto it = cache.find(beams);
  if (it == cache.end()) it = cache.emplace(beams, bench::simulatedDynamicPairs(beams, 20)).first;
  return it->second;
}

/** One alignment per iteration, cycling through the pairs. */
void alignAll(benchmark::State& state, pcl::Registration<Point, Point>& registration, bool dense) {
  const std::vector<Pair>& ps = pairs(static_cast<int>(state.range(0)));
  Cloud aligned;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pair& p = ps[k++ % ps.size()];
    registration.setInputTarget(dense ? p.dense_target : p.target);
    registration.setInputSource(dense ? p.dense_source : p.source);
    registration.align(aligned);
    benchmark::DoNotOptimize(aligned.data());
  }
}

void BM_Psm(benchmark::State& state) {
  PolarScanMatching<Point, Point> psm;
  alignAll(state, psm, false);
}

void BM_RobustPipeline(benchmark::State& state) {
  RobustScanMatching<Point, Point> robust;
  alignAll(state, robust, false);
}

void BM_RobustPipelineRestore(benchmark::State& state) {
  RobustScanMatching<Point, Point> robust;
  robust.setTargetHandling(MovedTargetHandling::kRestore);
  alignAll(state, robust, false);
}

void BM_Icp(benchmark::State& state) {
  pcl::IterativeClosestPoint<Point, Point> icp;
  icp.setMaxCorrespondenceDistance(0.5);
  icp.setMaximumIterations(50);
  alignAll(state, icp, true);
}

/** A hall pair (a crowd) and its true pose. */
simulation::ScanPair hallPair(int beams) {
  simulation::PairGeneratorConfig config;
  if (beams != 181) config.sensor = simulation::RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx, 0.01);
  config.families = {simulation::SceneFamily::kHall};
  return simulation::PairGenerator(config).generate(0);
}

/** Detection in one scan against the other at the true pose: the pipeline's per-scan work after a match
  * when it removes what moved (the default). */
void BM_DetectOneScan(benchmark::State& state) {
  const simulation::ScanPair sp = hallPair(static_cast<int>(state.range(0)));
  const Eigen::Vector3d truth(sp.truth.x, sp.truth.y, sp.truth.theta);
  const Eigen::Matrix3d covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
  MovedReturnDetector detector;
  std::size_t targets = 0;
  for (auto _ : state) targets = detector.detect(sp.reference, sp.current, truth, covariance).targets.size();
  state.counters["targets"] = static_cast<double>(targets);
}

/** Detection and restoration (linear interpolation) of one scan. */
void BM_DetectAndRestoreOneScan(benchmark::State& state) {
  const simulation::ScanPair sp = hallPair(static_cast<int>(state.range(0)));
  const Eigen::Vector3d truth(sp.truth.x, sp.truth.y, sp.truth.theta);
  const Eigen::Matrix3d covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
  MovedReturnDetector detector;
  ScanRestorer restorer;
  std::size_t targets = 0;
  for (auto _ : state) {
    const MovedReturns& moved = detector.detect(sp.reference, sp.current, truth, covariance);
    targets = moved.targets.size();
    benchmark::DoNotOptimize(restorer.restore(sp.reference, moved.targets, detector.getSegmentation()).data());
  }
  state.counters["targets"] = static_cast<double>(targets);
}

BENCHMARK(BM_Psm)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_RobustPipeline)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_RobustPipelineRestore)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_DetectOneScan)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_DetectAndRestoreOneScan)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_Icp)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);

/** Console output plus the medians and the ratios of this run. */
class SummaryReporter : public polarscan::bench::MedianReporter {
 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::cout << "\nSummary (median CPU time per pair, 20 dynamic simulated pairs, zero guess):\n";
    for (const std::string beams : {"181", "1081"}) {
      const double psm = median("BM_Psm/" + beams), robust = median("BM_RobustPipeline/" + beams);
      const double restore = median("BM_RobustPipelineRestore/" + beams);
      const double one = median("BM_DetectAndRestoreOneScan/" + beams), icp = median("BM_Icp/" + beams);
      const double detect = median("BM_DetectOneScan/" + beams);
      std::cout << "  " << beams << " beams: PSM " << psm << " us, pipeline (remove) " << robust << " us = "
                << robust / psm << "x PSM, pipeline (restore) " << restore << " us = " << restore / psm
                << "x PSM; detect one scan " << detect << " us = " << 100.0 * detect / psm
                << " % of PSM; detect + restore one scan " << one << " us = " << 100.0 * one / psm
                << " % of PSM; ICP " << icp << " us = " << icp / robust << "x the pipeline\n";
    }
  }
};

}  // namespace

int main(int argc, char** argv) { return polarscan::bench::runBenchmarks<SummaryReporter>(argc, argv); }
