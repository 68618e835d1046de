// Polar Scan Matching per match against PCL's IterativeClosestPoint on the same ray-cast pairs.
//
// Pairs: the test room seen by a SICK LMS200 (181 beams over 180 deg) and by a Hokuyo UTM-30LX
// (1081 beams over 270 deg); four current poses 0.2-0.4 m and 3-8 deg from the reference, matched from
// the identity guess. "Walkers": the first 20 dynamic pairs of `polarscan simulate --seed 1` (corridors,
// offices, halls, junctions with people and doors; every return to 30 m) at 181 and 1081 beams, where the
// robust weights, the full range and the restarts cost what the room does not (issue 18). Every match sets a new target (PSM preprocesses it, ICP builds its kd-tree), so the
// numbers are per scan pair; "cached_target" keeps the target (scan-to-keyframe use). ICP runs with
// PCL's default parameters on the NaN-free clouds. The summary printed at the end gives the median time
// (CPU time: the machine is shared) per match and the ICP / PSM ratio.
#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <pcl/filters/filter.h>
#include <pcl/registration/icp.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/simulation/ray_caster.h>

#include "median_reporter.h"
#include "pair_clouds.h"

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using polarscan::SensorModel;
namespace sim = polarscan::simulation;

sim::Scene benchRoom() {
  sim::Scene s;
  const std::vector<Eigen::Vector2d> outer{{-3, -2.5}, {1.0, -2.5}, {1.0, -3.2}, {2.0, -3.2}, {2.0, -2.5},
                                           {5, -2.5},  {5, 3.5},    {-3, 3.5}};
  for (std::size_t i = 0; i < outer.size(); ++i) s.walls.push_back({outer[i], outer[(i + 1) % outer.size()]});
  const std::vector<Eigen::Vector2d> cabinet{{3.2, 1.8}, {4.4, 1.8}, {4.4, 2.6}, {3.2, 2.6}};
  for (std::size_t i = 0; i < cabinet.size(); ++i) s.walls.push_back({cabinet[i], cabinet[(i + 1) % cabinet.size()]});
  s.discs.push_back({{-1.5, 2.0}, 0.25});
  return s;
}

using Pair = polarscan::bench::PairClouds;

std::vector<Pair> makePairs(SensorModel model) {
  const sim::RangeSensor sensor = sim::RangeSensor::fromModel(model, 0.01);
  std::mt19937 rng(11);
  const sim::Scene scene = benchRoom();
  std::vector<Pair> pairs;
  const double d = M_PI / 180;
  for (const sim::Pose2& p : {sim::Pose2{0.3, 0.2, 5 * d}, sim::Pose2{-0.2, 0.25, -3 * d}, sim::Pose2{0.35, -0.1, 8 * d},
                              sim::Pose2{0.1, -0.3, -6 * d}}) {
    const polarscan::PolarScan reference = sim::castScan(scene, {0, 0, 0}, sensor, &rng);
    pairs.push_back(polarscan::bench::pairClouds(reference, sim::castScan(scene, p, sensor, &rng)));
  }
  return pairs;
}

const std::vector<Pair>& pairs(SensorModel model) {
  static std::map<SensorModel, std::vector<Pair>> cache;
  auto it = cache.find(model);
  if (it == cache.end()) it = cache.emplace(model, makePairs(model)).first;
  return it->second;
}

SensorModel modelOf(const benchmark::State& state) {
  return state.range(0) == 181 ? SensorModel::kSickLms200_181 : SensorModel::kHokuyoUtm30lx;
}

void BM_Psm(benchmark::State& state) {
  const std::vector<Pair>& ps = pairs(modelOf(state));
  polarscan::PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ> psm;
  Cloud aligned;
  std::size_t k = 0, failures = 0;
  for (auto _ : state) {
    const Pair& p = ps[k++ % ps.size()];
    psm.setInputTarget(p.target);
    psm.setInputSource(p.source);
    psm.align(aligned);
    failures += psm.hasConverged() ? 0 : 1;
    benchmark::DoNotOptimize(aligned.data());
  }
  if (failures) state.SkipWithError("PSM did not converge");
  state.counters["iterations"] = psm.getResult().iterations;
}

const std::vector<Pair>& walkerPairs(int beams) {
  static std::map<int, std::vector<Pair>> cache;
  auto it = cache.find(beams);
  if (it == cache.end()) it = cache.emplace(beams, polarscan::bench::simulatedDynamicPairs(beams, 20)).first;
  return it->second;
}

/** PSM on the walker pairs; a failed match is reported in the counters, not an error (some pairs fail). */
void BM_PsmWalkers(benchmark::State& state) {
  const std::vector<Pair>& ps = walkerPairs(static_cast<int>(state.range(0)));
  polarscan::PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ> psm;
  Cloud aligned;
  std::size_t k = 0, failures = 0, iterations = 0;
  for (auto _ : state) {
    const Pair& p = ps[k++ % ps.size()];
    psm.setInputTarget(p.target);
    psm.setInputSource(p.source);
    psm.align(aligned);
    failures += psm.hasConverged() ? 0 : 1;
    iterations += static_cast<std::size_t>(psm.getResult().iterations);
    benchmark::DoNotOptimize(aligned.data());
  }
  state.counters["failed"] = benchmark::Counter(static_cast<double>(failures), benchmark::Counter::kAvgIterations);
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}

void BM_IcpWalkers(benchmark::State& state) {
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;  // PCL defaults
  polarscan::bench::alignDenseInTurn(state, icp, walkerPairs(static_cast<int>(state.range(0))));
}

void BM_PsmCachedTarget(benchmark::State& state) {
  const Pair& p = pairs(modelOf(state)).front();
  polarscan::PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ> psm;
  psm.setInputTarget(p.target);
  psm.setInputSource(p.source);
  Cloud aligned;
  for (auto _ : state) {
    psm.align(aligned);
    benchmark::DoNotOptimize(aligned.data());
  }
  if (!psm.hasConverged()) state.SkipWithError("PSM did not converge");
}

void BM_Icp(benchmark::State& state) {
  const std::vector<Pair>& ps = pairs(modelOf(state));
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;  // PCL defaults
  polarscan::bench::alignDenseInTurn(state, icp, ps);
}

BENCHMARK(BM_Psm)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PsmCachedTarget)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_Icp)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PsmWalkers)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_IcpWalkers)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond)->Repetitions(5);

/** Console output plus a summary of the medians and the ICP / PSM ratios. */
class SummaryReporter : public polarscan::bench::MedianReporter {
 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::cout << "\nSummary (median CPU time per match, new target every match unless cached):\n";
    for (const char* beams : {"181", "1081"}) {
      const double psm = median("BM_Psm/" + std::string(beams));
      const double cached = median("BM_PsmCachedTarget/" + std::string(beams));
      const double icp = median("BM_Icp/" + std::string(beams));
      std::cout << "  " << beams << " beams: PSM " << psm << " us (cached target " << cached << " us), ICP " << icp
                << " us, ICP/PSM = " << (psm > 0 ? icp / psm : 0.0) << "x\n";
    }
    for (const char* beams : {"181", "1081"}) {
      const double psm = median("BM_PsmWalkers/" + std::string(beams));
      const double icp = median("BM_IcpWalkers/" + std::string(beams));
      std::cout << "  " << beams << " beams, 20 pairs with walkers: PSM " << psm << " us, ICP " << icp
                << " us, ICP/PSM = " << (psm > 0 ? icp / psm : 0.0) << "x\n";
    }
  }
};

}  // namespace

int main(int argc, char** argv) { return polarscan::bench::runBenchmarks<SummaryReporter>(argc, argv); }
