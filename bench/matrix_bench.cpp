// The whole method matrix (psm, icp, icp2d, ndt2d, each without and with every restoration) on one
// simulated dynamic set in one process. Per method: mean match time and mean restoration time (both scans)
// per pair, as ratios to PCL ICP's match time measured on the same pairs in the same run, plus the
// success rate at 5 cm / 1 deg for context.
//
//   matrix_bench [--pairs=N] [google benchmark flags]      (N: pairs in the set, default 60; 181 beams)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <pcl/console/print.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/evaluation/metrics.h>
#include <polarscan/simulation/pair_generator.h>

namespace {

using namespace polarscan;

struct BenchPair {
  evaluation::ScanCloud reference, current;
  Eigen::Vector3d truth;
};

std::vector<BenchPair> g_pairs;
double g_icp_match_us = 0.0;

std::vector<BenchPair> makePairs(std::size_t n) {
  simulation::PairGeneratorConfig config;  // the paper's 181 beams / 180 deg, 1 cm noise, all families
  config.seed = 2013;
  std::vector<BenchPair> pairs;
  for (const auto& p : simulation::generatePairs(config, n)) {
    BenchPair b;
    fromPolarScan(p.reference, b.reference);
    fromPolarScan(p.current, b.current);
    b.truth = {p.truth.x, p.truth.y, p.truth.theta};
    pairs.push_back(std::move(b));
  }
  return pairs;
}

/** Mean match time of plain PCL ICP over the set [us]: the unit of every ratio. */
double icpMeanMatchUs() {
  evaluation::MethodRunner icp(evaluation::parseMethod("icp"));
  double sum = 0.0;
  for (const auto& p : g_pairs) sum += icp.match(p.reference, p.current, Eigen::Vector3d::Zero()).match_us;
  return sum / static_cast<double>(g_pairs.size());
}

void BM_Method(benchmark::State& state, const evaluation::Method& method) {
  evaluation::MethodRunner runner(method);
  double match_us = 0.0, restore_us = 0.0;
  std::size_t matches = 0, successes = 0;
  const evaluation::SuccessThreshold strict = evaluation::defaultThresholds().front();
  for (auto _ : state) {
    for (const auto& p : g_pairs) {
      const auto outcome = runner.match(p.reference, p.current, Eigen::Vector3d::Zero());
      benchmark::DoNotOptimize(outcome.pose);
      match_us += outcome.match_us;
      restore_us += outcome.restore_us;
      const auto e = evaluation::poseError(outcome.pose, p.truth);
      if (outcome.converged && e.translation <= strict.translation && e.rotation <= strict.rotation) ++successes;
      ++matches;
    }
  }
  const double n = static_cast<double>(matches);
  state.counters["match_us"] = match_us / n;
  state.counters["restore_us"] = restore_us / n;
  state.counters["match_vs_icp"] = match_us / n / g_icp_match_us;
  state.counters["restore_vs_icp"] = restore_us / n / g_icp_match_us;
  state.counters["ok_5cm_1deg"] = static_cast<double>(successes) / n;
  state.SetItemsProcessed(static_cast<std::int64_t>(matches));
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 60;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--pairs=", 8) == 0)
      n = static_cast<std::size_t>(std::strtoul(argv[i] + 8, nullptr, 10));
    else
      args.push_back(argv[i]);
  }
  if (n == 0) {
    std::fprintf(stderr, "matrix_bench: --pairs must be >= 1\n");
    return 2;
  }
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // NDT2D's "no overlap" shows as ok_5cm_1deg
  g_pairs = makePairs(n);
  g_icp_match_us = icpMeanMatchUs();
  std::printf("matrix_bench: %zu simulated pairs (181 beams, all families, seed 2013); PCL ICP mean match %.1f us "
              "= 1.0 in the *_vs_icp columns\n", n, g_icp_match_us);
  for (const char* matcher : {"psm", "icp", "icp2d", "ndt2d"}) {
    for (const char* restore : {"", "+linear", "+nearest", "+polynomial", "+cartesian"}) {
      const std::string name = std::string(matcher) + restore;
      benchmark::RegisterBenchmark(name.c_str(), BM_Method, evaluation::parseMethod(name))
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
  int bench_argc = static_cast<int>(args.size());
  benchmark::Initialize(&bench_argc, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
