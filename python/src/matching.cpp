// polarscan.PolarScanMatcher, RobustMatcher, Matcher and MatchResult: evaluation::MethodRunner from Python,
// the code path of `polarscan match`.
#include "matching.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <polarscan/evaluation/method.h>

#include "keyword_parameters.h"
#include "scan.h"

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

const std::vector<std::string> kPsm{"psm"};
const std::vector<std::string> kAll{"psm", "restoration", "robust"};

/** A configured MethodRunner; the Python classes differ only in how they pick the method. */
class Matcher {
 public:
  Matcher(const evaluation::Method& method, const evaluation::MatcherConfig& config) : runner_(method, config) {}

  evaluation::MatchOutcome match(const Scan& reference, const Scan& current, const Eigen::Vector3d& guess) {
    py::gil_scoped_release release;
    return runner_.match(*reference.cloud, *current.cloud, guess);
  }
  std::string method() const { return evaluation::toString(runner_.getMethod()); }
  const evaluation::MatcherConfig& config() const { return runner_.getConfig(); }

 private:
  evaluation::MethodRunner runner_;
};

struct PolarScanMatcher : Matcher {
  explicit PolarScanMatcher(const py::kwargs& kw) : Matcher(evaluation::Method(), configFromKeywords(kw, kPsm)) {}
};

evaluation::Method robustMethod(const std::string& handling, const evaluation::MatcherConfig& config) {
  if (handling != "remove" && handling != "restore")
    throw py::value_error("handling: unknown value '" + handling + "' (expected remove|restore)");
  evaluation::Method method;
  method.targets = evaluation::TargetSource::kMoved;
  if (handling == "restore") method.restore = config.restoration.interpolation;
  return method;
}

struct RobustMatcher : Matcher {
  RobustMatcher(const std::string& handling, const evaluation::MatcherConfig& config)
      : Matcher(robustMethod(handling, config), config) {}
};

evaluation::Method parseMethodOrRaise(const std::string& text) {
  try {
    return evaluation::parseMethod(text);
  } catch (const evaluation::MethodError& e) {
    throw py::value_error(std::string("method: ") + e.what());
  }
}

template <typename Class>
void defineMatch(Class& cls) {
  cls.def("match", [](Matcher& m, const Scan& ref, const Scan& cur, const py::object& guess) {
    return m.match(ref, cur, poseArgument(guess, "guess"));
  }, py::arg("ref"), py::arg("cur"), py::arg("guess") = py::make_tuple(0.0, 0.0, 0.0),
          "Matches `cur` against `ref` from `guess` = (x [m], y [m], theta [rad]), the expected pose of cur's\n"
          "sensor in ref's frame. Returns a MatchResult; a failed match has converged False and a reason.")
      .def_property_readonly("method", &Matcher::method, "the method string, e.g. 'psm+moved'")
      .def_property_readonly("params", [](const Matcher& m) { return configDict(m.config(), kAll); },
                             "the parameters as {name: text}, as `polarscan params` writes them");
}

}  // namespace

void bindMatching(py::module_& m) {
  py::class_<evaluation::MatchOutcome>(m, "MatchResult", "The outcome of one match.")
      .def_property_readonly("pose", [](const evaluation::MatchOutcome& r) { return r.pose; },
                             "(x [m], y [m], theta [rad]) of the current sensor in the reference frame; never NaN "
                             "(a failed match gives its guess)")
      .def_property_readonly("covariance", [](const evaluation::MatchOutcome& r) { return r.covariance; },
                             "3x3 covariance of (x, y, theta) [m^2, rad^2]; NaN for matchers without one (ICP, NDT)")
      .def_readonly("converged", &evaluation::MatchOutcome::converged)
      .def_readonly("reason", &evaluation::MatchOutcome::reason, "why the match failed; '' when it converged")
      .def_readonly("iterations", &evaluation::MatchOutcome::iterations)
      .def_readonly("match_us", &evaluation::MatchOutcome::match_us, "wall time of the matcher [us]")
      .def_readonly("restore_us", &evaluation::MatchOutcome::restore_us,
                    "wall time restoring both scans [us]: the paper's targets, or for +moved methods detecting what moved and "
                    "removing or restoring it (not in match_us)")
      .def("__repr__", [](const evaluation::MatchOutcome& r) {
        return "<polarscan.MatchResult pose (" + std::to_string(r.pose.x()) + ", " + std::to_string(r.pose.y()) + ", " +
               std::to_string(r.pose.z()) + ") " + (r.converged ? "converged" : "failed: " + r.reason) + ">";
      });

  py::class_<Matcher> matcher(m, "Matcher",
                              ("Any method of `polarscan match`/`eval`: Matcher(method='psm+linear+moved', **params).\n\n" +
                               parameterDocs(kAll)).c_str());
  matcher.def(py::init([](const std::string& method, const py::kwargs& kw) {
    return new Matcher(parseMethodOrRaise(method), configFromKeywords(kw, kAll));
  }), py::arg("method") = "psm");
  defineMatch(matcher);

  py::class_<PolarScanMatcher, Matcher> psm(
      m, "PolarScanMatcher",
      ("Polar Scan Matching (Diosi & Kleeman 2007): PolarScanMatcher(**params).match(ref, cur, guess=(0, 0, 0)).\n\n" +
       parameterDocs(kPsm)).c_str());
  psm.def(py::init([](const py::kwargs& kw) { return new PolarScanMatcher(kw); }));

  py::class_<RobustMatcher, Matcher> robust(
      m, "RobustMatcher",
      ("The robust pipeline (robust/): match, find what moved between the scans, remove it (handling='remove')\n"
       "or restore it with the `interpolation` (handling='restore'), match again.\n\n" + parameterDocs(kAll)).c_str());
  robust.def(py::init([](const std::string& handling, const py::kwargs& kw) {
    return new RobustMatcher(handling, configFromKeywords(kw, kAll));
  }), py::arg("handling") = "remove");
}

}  // namespace python
}  // namespace polarscan
