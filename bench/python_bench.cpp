// The cost of calling the matcher from Python, beyond the C++ match (issue 10: aim <= 10 us per match).
//
// One process runs the same match both ways: evaluation::MethodRunner::match in C++, and
// polarscan.PolarScanMatcher().match(ref, cur, guess) in an embedded interpreter (pybind11::embed) that
// imports the built module. Python is called two ways: through the object protocol from C++ (what a
// Python caller's method call costs: argument conversion, dispatch, GIL release, the result object), and
// as a compiled Python statement evaluated per iteration (adds the bytecode interpreter). Scans: a bundled
// MIT CSAIL pair (361 beams) read from the same PCD files, ICP (PCL defaults, via MethodRunner) as the
// usual yardstick. The "no-op" pair has a scan without returns, so the match stops before matching: there
// the difference between Python and C++ is the call overhead alone, with little noise. The summary gives
// the medians (CPU time: the machine is shared) and the differences.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <string>

#include <pybind11/embed.h>

#include <polarscan/evaluation/method.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/io/scan_pcd.h>

#include "median_reporter.h"

namespace py = pybind11;

namespace {

using polarscan::evaluation::ScanCloud;

const std::string kPairs = POLARSCAN_DATA_DIR "/mit-csail/pairs/";
const std::string kRef = kPairs + "mit-csail_00008_ref.pcd";
const std::string kCur = kPairs + "mit-csail_00008_cur.pcd";
const std::string kEmpty = (std::filesystem::temp_directory_path() / "polarscan_python_bench_empty.pcd").string();

/** A scan of 361 beams without a return (the no-op pair's reference). */
void writeEmptyScan() {
  ScanCloud cloud;
  cloud.resize(361, pcl::PointXYZ(std::nanf(""), std::nanf(""), std::nanf("")));
  cloud.width = 361;
  cloud.height = 1;
  cloud.is_dense = false;
  polarscan::io::saveScanPCD(kEmpty, cloud, polarscan::ScanGeometry::centered(361, M_PI));
}

ScanCloud load(const std::string& path) {
  ScanCloud cloud;
  polarscan::io::loadScanPCD(path, cloud);
  return cloud;
}

void cppMatch(benchmark::State& state, const std::string& method, const std::string& ref_path) {
  const ScanCloud ref = load(ref_path), cur = load(kCur);
  polarscan::evaluation::MethodRunner runner(polarscan::evaluation::parseMethod(method));
  for (auto _ : state) {
    auto outcome = runner.match(ref, cur, Eigen::Vector3d::Zero());
    benchmark::DoNotOptimize(outcome);
  }
}

/** The interpreter's globals with polarscan imported and m, ref, cur, guess set. */
py::dict pythonScope(const std::string& ref_path) {
  py::dict scope;
  py::exec("import sys\nsys.path.insert(0, '" POLARSCAN_PYTHON_DIR "')\nimport polarscan", scope);
  scope["m"] = py::module_::import("polarscan").attr("PolarScanMatcher")();
  scope["ref"] = py::module_::import("polarscan").attr("read_pcd")(ref_path);
  scope["cur"] = py::module_::import("polarscan").attr("read_pcd")(kCur);
  scope["guess"] = py::make_tuple(0.0, 0.0, 0.0);
  return scope;
}

void pythonCall(benchmark::State& state, const std::string& ref_path) {
  py::dict scope = pythonScope(ref_path);
  const py::object match = scope["m"].attr("match");
  const py::object ref = scope["ref"], cur = scope["cur"], guess = scope["guess"];
  for (auto _ : state) {
    py::object result = match(ref, cur, guess);
    benchmark::DoNotOptimize(result.ptr());
  }
}

void pythonStatement(benchmark::State& state, const std::string& ref_path) {
  py::dict scope = pythonScope(ref_path);
  const py::module_ builtins = py::module_::import("builtins");
  const py::object code = builtins.attr("compile")("r = m.match(ref, cur, guess)", "<bench>", "exec");
  const py::object exec = builtins.attr("exec");
  for (auto _ : state) exec(code, scope);
}

void BM_CppPsm(benchmark::State& state) { cppMatch(state, "psm", kRef); }
void BM_PythonPsm(benchmark::State& state) { pythonCall(state, kRef); }
void BM_PythonPsmStatement(benchmark::State& state) { pythonStatement(state, kRef); }
void BM_CppNoop(benchmark::State& state) { cppMatch(state, "psm", kEmpty); }
void BM_PythonNoop(benchmark::State& state) { pythonCall(state, kEmpty); }
void BM_PythonNoopStatement(benchmark::State& state) { pythonStatement(state, kEmpty); }
void BM_CppIcp(benchmark::State& state) { cppMatch(state, "icp", kRef); }

BENCHMARK(BM_CppPsm)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PythonPsm)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PythonPsmStatement)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_CppNoop)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PythonNoop)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_PythonNoopStatement)->Unit(benchmark::kMicrosecond)->Repetitions(5);
BENCHMARK(BM_CppIcp)->Unit(benchmark::kMicrosecond)->Repetitions(5);

class SummaryReporter : public polarscan::bench::MedianReporter {
 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double cpp = median("BM_CppPsm/"), py_call = median("BM_PythonPsm/"), py_stmt = median("BM_PythonPsmStatement/");
    const double noop = median("BM_CppNoop/"), noop_call = median("BM_PythonNoop/"),
                 noop_stmt = median("BM_PythonNoopStatement/");
    const double icp = median("BM_CppIcp/");
    std::cout << "\nSummary (median CPU time per match, MIT CSAIL pair, 361 beams):\n"
              << "  PSM from C++ " << cpp << " us, from Python " << py_call << " us (call) / " << py_stmt
              << " us (statement): overhead " << py_call - cpp << " / " << py_stmt - cpp << " us\n"
              << "  no-op match (a scan without returns) from C++ " << noop << " us, from Python " << noop_call
              << " / " << noop_stmt << " us: call overhead " << noop_call - noop << " / " << noop_stmt - noop << " us\n"
              << "  ICP from C++ " << icp << " us, ICP/PSM = " << (cpp > 0 ? icp / cpp : 0.0) << "x\n";
  }
};

}  // namespace

int main(int argc, char** argv) {
  writeEmptyScan();
  py::scoped_interpreter interpreter;  // alive while the benchmarks run
  return polarscan::bench::runBenchmarks<SummaryReporter>(argc, argv);
}
