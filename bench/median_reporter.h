#pragma once
// Console output that also keeps the median CPU time of every repeated benchmark, for the summaries the
// benchmarks print at the end (ratios measured in the same run).

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace polarscan {
namespace bench {

/** \brief A benchmark program's main(): runs the benchmarks the arguments select into a `Reporter` (a
  * MedianReporter that prints its summary in Finalize()). Returns 1 on an unrecognized argument. */
template <typename Reporter>
int runBenchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
        median_us_[run.run_name.function_name + "/" + run.run_name.args] = run.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }

 protected:
  /** \brief The median CPU time of "BM_Name/args" [us]; 0 when it did not run. */
  double median(const std::string& key) const {
    const auto it = median_us_.find(key);
    return it == median_us_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> median_us_;
};

}  // namespace bench
}  // namespace polarscan
