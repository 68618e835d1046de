#include <polarscan/evaluation/method.h>

#include <algorithm>
#include <array>
#include <utility>

namespace polarscan {
namespace evaluation {

namespace {

const std::array<std::pair<MatcherKind, const char*>, 4> kMatcherNames{{
    {MatcherKind::kPsm, "psm"},
    {MatcherKind::kIcp, "icp"},
    {MatcherKind::kIcp2d, "icp2d"},
    {MatcherKind::kNdt2d, "ndt2d"},
}};

template <typename Table>
std::string joinNames(const Table& table) {
  std::string out;
  for (const auto& entry : table) out += (out.empty() ? "" : ", ") + std::string(entry.second);
  return out;
}

Interpolation parseInterpolationName(const std::string& name, const std::string& method) {
  try {
    return parseInterpolation(name);
  } catch (const std::invalid_argument& e) {
    throw MethodError("method '" + method + "': " + e.what());
  }
}

}  // namespace

constexpr const char* kMovedSuffix = "+moved";
constexpr const char* kWide = "wide";
constexpr const char* kRefine = "refine";

bool operator==(const Method& a, const Method& b) {
  return a.matcher == b.matcher && a.restore == b.restore && a.targets == b.targets && a.wide == b.wide &&
         a.refine == b.refine;
}

std::string toString(MatcherKind matcher) {
  for (const auto& entry : kMatcherNames)
    if (matcher == entry.first) return entry.second;
  return "?";
}

std::string toString(const Method& method) {
  std::string out = toString(method.matcher);
  if (method.wide) out += std::string("+") + kWide;
  if (method.refine) out += std::string("+") + kRefine;
  if (method.restore) out += std::string("+") + polarscan::toString(*method.restore);
  if (method.targets == TargetSource::kMoved) out += kMovedSuffix;
  return out;
}

MatcherKind parseMatcherKind(const std::string& name) {
  for (const auto& entry : kMatcherNames)
    if (name == entry.second) return entry.first;
  throw MethodError("unknown matcher '" + name + "' (valid: " + joinNames(kMatcherNames) + ")");
}

Method parseMethod(const std::string& text) {
  const std::string suffix = kMovedSuffix;
  if (text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0) {
    Method method = parseMethod(text.substr(0, text.size() - suffix.size()));
    if (method.targets == TargetSource::kMoved) throw MethodError("method '" + text + "': '+moved' appears twice");
    method.targets = TargetSource::kMoved;
    return method;
  }
  const auto plus = text.find('+');
  const std::string matcher = text.substr(0, plus);
  if (matcher.empty()) throw MethodError("method '" + text + "': missing matcher before '+' (valid: " +
                                         joinNames(kMatcherNames) + ")");
  Method method;
  try {
    method.matcher = parseMatcherKind(matcher);
  } catch (const MethodError& e) {
    throw MethodError("method '" + text + "': " + e.what());
  }
  if (plus == std::string::npos) return method;
  std::string rest = text.substr(plus + 1);
  // The stage words in their order: true and `rest` past the word and its '+' when it starts with it
  // (`ended` when the word was the last part).
  bool ended = false;
  const auto stage = [&rest, &ended](const std::string& word) {
    if (ended || rest.compare(0, word.size(), word) != 0 || (rest.size() != word.size() && rest[word.size()] != '+'))
      return false;
    ended = rest.size() == word.size();
    rest = ended ? std::string() : rest.substr(word.size() + 1);
    return true;
  };
  method.wide = stage(kWide);
  method.refine = stage(kRefine);
  if (ended) return method;
  method.restore = parseInterpolationName(rest, text);
  return method;
}

std::vector<Method> parseMethodList(const std::string& text) {
  std::vector<Method> methods;
  std::size_t begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.empty()) throw MethodError("method list '" + text + "': empty item");
    const Method method = parseMethod(item);
    if (std::find(methods.begin(), methods.end(), method) != methods.end())
      throw MethodError("method list '" + text + "': '" + item + "' appears twice");
    methods.push_back(method);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return methods;
}

std::vector<Method> defaultMethods() {
  std::vector<Method> methods{{MatcherKind::kPsm, std::nullopt, TargetSource::kPaper},
                              {MatcherKind::kPsm, std::nullopt, TargetSource::kMoved},
                              {MatcherKind::kPsm, Interpolation::kLinear, TargetSource::kMoved}};
  for (Interpolation i : {Interpolation::kLinear, Interpolation::kNearest, Interpolation::kPolynomial,
                          Interpolation::kCartesian})
    methods.push_back({MatcherKind::kPsm, i, TargetSource::kPaper});
  methods.push_back({MatcherKind::kIcp, std::nullopt, TargetSource::kPaper});
  methods.push_back({MatcherKind::kIcp, std::nullopt, TargetSource::kMoved});
  methods.push_back({MatcherKind::kIcp, Interpolation::kLinear, TargetSource::kPaper});
  return methods;
}

}  // namespace evaluation
}  // namespace polarscan
