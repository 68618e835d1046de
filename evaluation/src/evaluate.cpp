#include <polarscan/evaluation/evaluate.h>

namespace polarscan {
namespace evaluation {

std::vector<PairResult> evaluateMethods(const std::vector<EvalPair>& pairs, const std::vector<Method>& methods,
                                        const EvaluationOptions& options) {
  std::vector<MethodRunner> runners;
  for (const auto& method : methods) runners.emplace_back(method, options.matcher);
  std::vector<PairResult> results;
  const std::size_t total = pairs.size() * methods.size();
  std::size_t done = 0;
  for (const auto& pair : pairs) {
    if (options.include_guess_row)
      results.push_back(guessOnlyResult(pair.id, pair.family, pair.guess, pair.truth, options.guess_name));
    for (auto& runner : runners) {
      PairResult r;
      r.id = pair.id;
      r.family = pair.family;
      r.method = toString(runner.getMethod());
      r.truth = pair.truth;
      r.guess = pair.guess;
      r.outcome = runner.match(*pair.reference, *pair.current, pair.guess);
      results.push_back(std::move(r));
      if (options.progress) options.progress(++done, total);
    }
  }
  return results;
}

}  // namespace evaluation
}  // namespace polarscan
