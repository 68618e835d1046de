// polarscan.simulate, load_pairs, load_relation_pairs, load_keyframe_pairs, evaluate, summarize: the
// simulator and the evaluator of `polarscan simulate` / `polarscan eval`.
#include "evaluation.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/evaluation/datasets.h>
#include <polarscan/evaluation/evaluate.h>
#include <polarscan/evaluation/method.h>
#include <polarscan/evaluation/metrics.h>
#include <polarscan/simulation/pair_generator.h>

#include "keyword_parameters.h"
#include "scan.h"

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

/** A scan pair with its guess and truth: what simulate() and the loaders give and evaluate() takes. */
struct Pair {
  std::string id;
  std::string family;
  Scan reference;
  Scan current;
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  int movers = 0;
};

Scan scanOfCloud(const evaluation::ScanCloud::ConstPtr& cloud) {
  Scan scan;
  scan.cloud = std::make_shared<evaluation::ScanCloud>(*cloud);
  scan.geometry = inferScanGeometry(*scan.cloud);
  return scan;
}

std::vector<Pair> fromEvalPairs(const std::vector<evaluation::EvalPair>& pairs) {
  std::vector<Pair> out;
  for (const auto& p : pairs)
    out.push_back({p.id, p.family, scanOfCloud(p.reference), scanOfCloud(p.current), p.guess, p.truth, 0});
  return out;
}

std::vector<Pair> simulate(std::size_t pairs, std::uint64_t seed, const std::string& sensor, double noise,
                           const std::string& scenes) {
  simulation::PairGeneratorConfig config;
  try {
    config.sensor = simulation::RangeSensor::fromModel(parseSensorModel(sensor), noise);
    config.families = simulation::parseSceneFamilies(scenes);
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
  config.seed = seed;
  std::vector<Pair> out;
  for (const auto& p : simulation::generatePairs(config, pairs)) {
    const auto& t = p.truth;
    out.push_back({p.id, simulation::toString(p.family), scanFromLaserScan(io::toLaserScan(p.reference)),
                   scanFromLaserScan(io::toLaserScan(p.current)), Eigen::Vector3d::Zero(),
                   Eigen::Vector3d(t.x, t.y, t.theta), p.movers});
  }
  return out;
}

std::vector<evaluation::PairResult> evaluate(const std::vector<Pair>& pairs, const std::vector<std::string>& methods,
                                             const py::kwargs& kw) {
  std::vector<evaluation::Method> parsed;
  try {
    for (const auto& m : methods) parsed.push_back(evaluation::parseMethod(m));
  } catch (const evaluation::MethodError& e) {
    throw py::value_error(std::string("methods: ") + e.what());
  }
  evaluation::EvaluationOptions options;
  options.matcher = configFromKeywords(kw, {"psm", "restoration", "robust"});
  std::vector<evaluation::EvalPair> input;
  for (const auto& p : pairs) input.push_back({p.id, p.family, p.reference.cloud, p.current.cloud, p.guess, p.truth});
  py::gil_scoped_release release;
  return evaluation::evaluateMethods(input, parsed, options);
}

py::list summarize(const std::vector<evaluation::PairResult>& results, bool per_family) {
  py::list out;
  for (const auto& s : evaluation::summarizeByMethod(results, per_family)) {
    py::dict d;
    d["method"] = s.method;
    d["family"] = s.family;
    d["pairs"] = s.pairs;
    d["converged"] = s.converged;
    for (std::size_t k = 0; k < s.thresholds.size(); ++k) d[py::str("ok@" + s.thresholds[k].label())] = s.success_rate[k];
    d["median_t_m"] = s.median_translation;
    d["mean_t_m"] = s.mean_translation;
    d["std_t_m"] = s.std_translation;
    d["median_r_rad"] = s.median_rotation;
    d["mean_r_rad"] = s.mean_rotation;
    d["std_r_rad"] = s.std_rotation;
    d["median_match_us"] = s.median_match_us;
    d["median_restore_us"] = s.median_restore_us;
    out.append(d);
  }
  return out;
}

}  // namespace

void bindEvaluation(py::module_& m) {
  py::class_<Pair>(m, "Pair", "Two scans with the guess and the true pose of the current sensor in the reference frame.")
      .def(py::init([](const Scan& reference, const Scan& current, const Eigen::Vector3d& guess,
                       const Eigen::Vector3d& truth, const std::string& id, const std::string& family) {
        return Pair{id, family, reference, current, guess, truth, 0};
      }), py::arg("reference"), py::arg("current"), py::arg("guess") = Eigen::Vector3d::Zero(),
          py::arg("truth") = Eigen::Vector3d::Zero(), py::arg("id") = "", py::arg("family") = "")
      .def_readonly("id", &Pair::id)
      .def_readonly("family", &Pair::family)
      .def_readonly("reference", &Pair::reference)
      .def_readonly("current", &Pair::current)
      .def_readonly("guess", &Pair::guess, "(x [m], y [m], theta [rad]) the matcher starts from")
      .def_readonly("truth", &Pair::truth, "true (x, y, theta) of the current sensor in the reference frame")
      .def_readonly("movers", &Pair::movers, "simulated pairs: walkers plus moving doors");

  m.def("simulate", &simulate, py::arg("pairs"), py::arg("seed") = 1, py::arg("sensor") = "utm30lx-181",
        py::arg("noise") = 0.01, py::arg("scenes") = "all",
        "Ray-cast scan pairs of dynamic scenes, as `polarscan simulate`: `pairs` pairs, deterministic per `seed`;\n"
        "sensor lms200|lms200-361|urg04lx|utm30lx|utm30lx-181; range noise sigma `noise` [m]; scenes a comma list of\n"
        "corridor, office, hall, junction, static, or all. Guess 0, truth the relative pose.");
  m.def("load_pairs", [](const std::string& dir) { return fromEvalPairs(evaluation::loadPairDirectory(dir)); },
        py::arg("dir"), "The pairs of a directory written by `polarscan simulate` (DIR/truth.tsv, DIR/<id>_{ref,cur}.pcd).");
  m.def("load_relation_pairs", [](const std::string& log, const std::string& relations, double max_gap) {
    return fromEvalPairs(evaluation::loadRelationPairs(log, relations, max_gap));
  }, py::arg("log"), py::arg("relations"), py::arg("max_gap") = 2.0,
        "Kuemmerle et al.'s relations on a CARMEN log: guess = odometry, truth = the relation (max_gap [s]).");
  m.def("load_keyframe_pairs", [](const std::string& log) { return fromEvalPairs(evaluation::loadKeyframePairs(log)); },
        py::arg("log"), "Consecutive keyframes of a GMapping-corrected log: guess = odometry, truth = corrected poses.");

  py::class_<evaluation::PairResult>(m, "PairResult", "One method on one pair.")
      .def_readonly("id", &evaluation::PairResult::id)
      .def_readonly("family", &evaluation::PairResult::family)
      .def_readonly("method", &evaluation::PairResult::method)
      .def_readonly("truth", &evaluation::PairResult::truth)
      .def_readonly("guess", &evaluation::PairResult::guess)
      .def_readonly("result", &evaluation::PairResult::outcome, "the MatchResult")
      .def_property_readonly("error", [](const evaluation::PairResult& r) {
        const auto e = r.matchError();
        return py::make_tuple(e.translation, e.rotation);
      }, "(|t_est - t_true| [m], |theta_est - theta_true| [rad]) of the matcher's pose");
  m.def("evaluate", &evaluate, py::arg("pairs"), py::arg("methods") = std::vector<std::string>{"psm"},
        ("evaluate(pairs, methods=['psm'], **params) -> [PairResult]: every method (MATCHER[+INTERP][+moved]) on\n"
         "every pair, as `polarscan eval`.\n\n" + parameterDocs({"psm", "restoration", "robust"})).c_str());
  m.def("summarize", &summarize, py::arg("results"), py::arg("per_family") = false,
        "Per method (and per family): success rates at 5 cm / 1 deg and 10 cm / 2 deg, error statistics, times.");
}

}  // namespace python
}  // namespace polarscan
