// `polarscan eval`: every method on a simulated pair set, a CARMEN log with relations, a GMapping keyframe
// log or a stationary ROS bag, as a table, JSON and a per-pair file (issue 4).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <pcl/console/print.h>

#include <polarscan/evaluation/datasets.h>
#include <polarscan/evaluation/evaluate.h>
#include <polarscan/evaluation/method.h>
#include <polarscan/evaluation/metrics.h>
#include <polarscan/io/atomic_file.h>
#include <polarscan/io/format_error.h>

#include "cli_options.h"
#include "matcher_options.h"
#include "command_registry.h"
#include "json_writer.h"
#include "progress_bar.h"
#include "trajectory_eval.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

using evaluation::EvalPair;
using evaluation::LoadStats;
using evaluation::PairResult;
using evaluation::Summary;

constexpr double kRadToDeg = 180.0 / M_PI;

/** \brief The data set and what it is called in the output. */
struct EvalSet {
  std::string mode;    ///< pairs, relations, keyframes, stationary
  std::string source;  ///< the file or directory
  std::vector<EvalPair> pairs;
  LoadStats stats;
  bool guess_row = false;  ///< print the odometry floor
};

EvalSet loadSet(const CommandLine& cl) {
  const int modes = cl.has("pairs") + cl.has("log") + cl.has("keyframes") + cl.has("bag");
  if (modes != 1) throw UsageError("give exactly one of --pairs, --log, --keyframes, --bag");
  const std::size_t limit = cl.get<std::size_t>("limit");
  EvalSet set;
  if (cl.has("pairs")) {
    set.mode = "pairs";
    set.source = cl.get<std::string>("pairs");
    set.pairs = evaluation::loadPairDirectory(set.source, limit, &set.stats);
  } else if (cl.has("log")) {
    if (!cl.has("relations")) throw UsageError("--log needs --relations REL");
    set.mode = "relations";
    set.source = cl.get<std::string>("log");
    requireInputFile(set.source, "--log");
    requireInputFile(cl.get<std::string>("relations"), "--relations");
    const double max_gap = cl.get<double>("max-gap");
    if (!(max_gap > 0.0)) throw UsageError("--max-gap must be > 0 seconds");
    set.pairs = evaluation::loadRelationPairs(set.source, cl.get<std::string>("relations"), max_gap, limit, &set.stats);
    set.guess_row = true;
  } else if (cl.has("keyframes")) {
    set.mode = "keyframes";
    set.source = cl.get<std::string>("keyframes");
    requireInputFile(set.source, "--keyframes");
    set.pairs = evaluation::loadKeyframePairs(set.source, limit, &set.stats);
    set.guess_row = true;
  } else {
    if (!cl.has("topic")) throw UsageError("--bag needs --topic T");
    if (!cl.get<bool>("stationary"))
      throw UsageError("--bag is evaluated only with --stationary (the scanner must not move: truth = 0)");
    set.mode = "stationary";
    set.source = cl.get<std::string>("bag");
    requireInputFile(set.source, "--bag");
    set.pairs = evaluation::loadStationaryBagPairs(set.source, cl.get<std::string>("topic"), limit, &set.stats);
  }
  if (set.pairs.empty())
    throw UsageError(set.source + ": no scan pairs to evaluate" +
                     (set.stats.skipped.empty() ? std::string()
                                                : " (" + std::to_string(set.stats.skipped.size()) +
                                                      " skipped, the first: " + set.stats.skipped.front().reason + ")"));
  return set;
}

void printTable(const EvalSet& set, const std::vector<Summary>& summaries) {
  std::printf("# %s: %s, %zu pairs", set.mode.c_str(), set.source.c_str(), set.pairs.size());
  if (set.stats.too_far_apart + set.stats.scan_not_found > 0)
    std::printf(" (of %zu relations: %zu too far apart, %zu without a scan)", set.stats.candidates,
                set.stats.too_far_apart, set.stats.scan_not_found);
  if (set.stats.without_odometry > 0) std::printf(" (%zu without odometry: guess 0)", set.stats.without_odometry);
  if (!set.stats.skipped.empty()) std::printf(", %zu skipped (unreadable)", set.stats.skipped.size());
  std::printf("\n");
  if (set.stats.saturation) std::printf("# saturation: %s\n", io::describe(*set.stats.saturation).c_str());
  for (const auto& skipped : set.stats.skipped)
    std::printf("# skipped %s: %s\n", skipped.item.c_str(), skipped.reason.c_str());
  std::printf("# errors are |t_est - t_true| and |theta_est - theta_true|; a failed match counts as failed and its "
              "error is the guess's\n");
  std::printf("%-16s %-12s %6s %6s", "method", "family", "pairs", "conv%");
  for (const auto& t : summaries.front().thresholds) std::printf(" %13s", ("ok@" + t.label()).c_str());
  std::printf(" %9s %9s %9s %9s %9s %9s %10s %10s\n", "med_t_cm", "mean_t_cm", "std_t_cm", "med_r_deg", "mean_r_deg",
              "std_r_deg", "match_us", "restore_us");
  for (const auto& s : summaries) {
    std::printf("%-16s %-12s %6zu %6.1f", s.method.c_str(), s.family.empty() ? "all" : s.family.c_str(), s.pairs,
                100.0 * static_cast<double>(s.converged) / static_cast<double>(s.pairs));
    for (double rate : s.success_rate) std::printf(" %12.1f%%", 100.0 * rate);
    std::printf(" %9.2f %9.2f %9.2f %9.3f %9.3f %9.3f %10.1f %10.1f\n", 100.0 * s.median_translation,
                100.0 * s.mean_translation, 100.0 * s.std_translation, kRadToDeg * s.median_rotation,
                kRadToDeg * s.mean_rotation, kRadToDeg * s.std_rotation, s.median_match_us, s.median_restore_us);
  }
}

/** \brief Whether the matchers' covariances hold their errors: per method with a covariance (and family),
  * the converged matches off by more than the first threshold, the NEES and the share outside the 99 %
  * ellipsoid. Meaningful only where the truth is exact (simulated pairs, the still scanner). */
void printConsistency(const std::vector<Summary>& summaries) {
  bool any = false;
  for (const auto& s : summaries) any = any || s.with_covariance > 0;
  if (!any) return;
  std::printf("# consistency of the converged matches: wrong = off by more than %s; NEES = mean squared Mahalanobis "
              "distance of the error under the match's own covariance (3 when consistent); out99 = outside the "
              "99 %% ellipsoid (> %.2f)\n",
              summaries.front().thresholds.front().label().c_str(), kChiSquare3Dof99);
  std::printf("%-16s %-12s %6s %7s %9s %7s\n", "method", "family", "conv", "wrong%", "NEES", "out99%");
  for (const auto& s : summaries) {
    if (s.with_covariance == 0) continue;
    const double converged = static_cast<double>(std::max<std::size_t>(s.converged, 1));
    std::printf("%-16s %-12s %6zu %6.1f%% %9.2f %6.1f%%\n", s.method.c_str(), s.family.empty() ? "all" : s.family.c_str(),
                s.converged, 100.0 * static_cast<double>(s.converged_wrong) / converged, s.mean_nees,
                100.0 * static_cast<double>(s.outside_99) / static_cast<double>(s.with_covariance));
  }
}

std::string summaryJson(const Summary& s) {
  JsonObject success;
  for (std::size_t k = 0; k < s.thresholds.size(); ++k) success.addNumber(s.thresholds[k].label(), s.success_rate[k]);
  JsonObject json;
  json.addString("method", s.method)
      .addString("family", s.family)
      .addInteger("pairs", static_cast<std::int64_t>(s.pairs))
      .addInteger("converged", static_cast<std::int64_t>(s.converged))
      .addRaw("success_rate", success.str())
      .addNumber("median_t_m", s.median_translation)
      .addNumber("mean_t_m", s.mean_translation)
      .addNumber("std_t_m", s.std_translation)
      .addNumber("median_r_deg", kRadToDeg * s.median_rotation)
      .addNumber("mean_r_deg", kRadToDeg * s.mean_rotation)
      .addNumber("std_r_deg", kRadToDeg * s.std_rotation)
      .addNumber("median_match_us", s.median_match_us)
      .addNumber("median_restore_us", s.median_restore_us)
      .addInteger("converged_wrong", static_cast<std::int64_t>(s.converged_wrong))
      .addInteger("with_covariance", static_cast<std::int64_t>(s.with_covariance))
      .addNumber("mean_nees", s.mean_nees)
      .addInteger("outside_99", static_cast<std::int64_t>(s.outside_99));
  return json.str();
}

/** \brief {"source": "none"|"cluster"|"param", "value": m (as the log prints it) or null, "readings": n,
  * "description": "..."}. */
std::string saturationJson(const io::Saturation& s) {
  char value[32] = "null";
  if (std::isfinite(s.value)) *std::to_chars(value, value + sizeof(value) - 1, s.value).ptr = '\0';
  JsonObject json;
  json.addString("source", s.source == io::SaturationSource::kCluster ? "cluster"
                           : s.source == io::SaturationSource::kParam ? "param"
                                                                      : "none")
      .addRaw("value", value)
      .addInteger("readings", static_cast<std::int64_t>(s.readings))
      .addString("description", io::describe(s));
  return json.str();
}

void printJson(const EvalSet& set, const std::vector<Summary>& summaries) {
  std::string array;
  for (const auto& s : summaries) array += (array.empty() ? "" : ",") + summaryJson(s);
  std::string skipped;
  for (const auto& k : set.stats.skipped) {
    JsonObject item;
    item.addString("item", k.item).addString("reason", k.reason);
    skipped += (skipped.empty() ? "" : ",") + item.str();
  }
  JsonObject json;
  json.addString("mode", set.mode)
      .addString("source", set.source)
      .addInteger("pairs", static_cast<std::int64_t>(set.pairs.size()))
      .addInteger("too_far_apart", static_cast<std::int64_t>(set.stats.too_far_apart))
      .addInteger("scan_not_found", static_cast<std::int64_t>(set.stats.scan_not_found))
      .addInteger("without_odometry", static_cast<std::int64_t>(set.stats.without_odometry))
      .addInteger("skipped", static_cast<std::int64_t>(set.stats.skipped.size()))
      .addRaw("skipped_inputs", "[" + skipped + "]");
  if (set.stats.saturation) json.addRaw("saturation", saturationJson(*set.stats.saturation));
  json.addRaw("summaries", "[" + array + "]");
  std::cout << json.str() << std::endl;
}

void writePerPair(const std::string& path, const std::vector<PairResult>& results) {
  io::AtomicFile file(path);
  std::ofstream& out = file.stream();
  out << "id\tmethod\tx\ty\ttheta\tconverged\tmatch_us\trestore_us\terr_t\terr_theta"
         "\tcov_xx\tcov_xy\tcov_xt\tcov_yy\tcov_yt\tcov_tt\n";
  char line[512];
  for (const auto& r : results) {
    const evaluation::PoseError e = r.matchError();
    const Eigen::Matrix3d& c = r.outcome.covariance;
    std::snprintf(line, sizeof line, "\t%.9f\t%.9f\t%.9f\t%d\t%.1f\t%.1f\t%.9f\t%.9f\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n",
                  r.outcome.pose.x(), r.outcome.pose.y(), r.outcome.pose.z(), r.outcome.converged ? 1 : 0,
                  r.outcome.match_us, r.outcome.restore_us, e.translation, e.rotation, c(0, 0), c(0, 1), c(0, 2),
                  c(1, 1), c(1, 2), c(2, 2));
    out << r.id << '\t' << r.method << line;
  }
  try {
    file.commit();
  } catch (const io::FormatError&) {
    throw UsageError("cannot write --per-pair file '" + path + "'");
  }
}

int runEval(const std::vector<std::string>& args) {
  CommandLine cl("eval",
                 "(--pairs DIR | --log LOG --relations REL [--max-gap S] | --keyframes LOG | --bag BAG --topic T "
                 "--stationary) [--methods a,b,c] [--json] [--per-pair FILE] | --trajectory FILE (--relations REL | "
                 "--keyframes LOG) [--json]",
                 "Runs scan matching methods (MATCHER[+INTERPOLATION][+moved]: matcher psm, icp, icp2d, ndt2d;\n"
                 "interpolation linear, nearest, polynomial, cartesian; +moved: targets detected across the two\n"
                 "scans after a first match, removed or restored with the interpolation) on a data set and prints per method the success rates at\n"
                 "5 cm / 1 deg and 10 cm / 2 deg, median, mean and std of the translation and rotation errors, and\n"
                 "the median match and restoration (both scans) times. A failed match counts as failed and its\n"
                 "error is that of its guess (Kuemmerle et al. 2009). Data sets:\n"
                 "  --pairs DIR        DIR/<id>_ref.pcd, DIR/<id>_cur.pcd, DIR/truth.tsv (polarscan simulate);\n"
                 "                     guess 0; one row per method and per family\n"
                 "  --log --relations  CARMEN log and Kuemmerle relations: the later scan against the earlier one\n"
                 "                     from the odometry guess; an 'odometry' row is the floor\n"
                 "  --keyframes LOG    consecutive keyframes of a GMapping-corrected log (.gz read directly):\n"
                 "                     corrected poses as truth, raw ODOM lines as guess (see docs/evaluation.md)\n"
                 "  --bag --stationary every scan of a still scanner against the first: the error is the motion\n"
                 "  --trajectory FILE  a trajectory of polarscan odometry/slam: relation errors on all relations\n"
                 "                     (--relations), or ATE and RPE against a keyframe log's poses (--keyframes),\n"
                 "                     paired by time, or by scan index where the times repeat or go back\n"
                 "A pair, relation or scan that cannot be read is skipped (listed in the summary) and the rest\n"
                 "is evaluated. Exit status: 0 done, 2 bad input or usage, 3 done but some inputs were skipped.");
  cl.options()
      ("pairs", po::value<std::string>(), "simulated pair directory")
      ("log", po::value<std::string>(), "CARMEN log (FLASER with odometry)")
      ("relations", po::value<std::string>(), "relation file: t1 t2 x y z roll pitch yaw per line")
      ("max-gap", po::value<double>()->default_value(2.0), "largest t2 - t1 of a relation used [s]")
      ("keyframes", po::value<std::string>(), "GMapping-corrected CARMEN log (plain or .gz)")
      ("bag", po::value<std::string>(), "ROS 1 bag")
      ("topic", po::value<std::string>(), "sensor_msgs/LaserScan topic of --bag")
      ("stationary", po::bool_switch(), "the bag's scanner does not move")
      ("methods", po::value<std::string>(),
       "comma-separated methods; default psm,psm+linear,psm+nearest,psm+polynomial,psm+cartesian,icp,icp+linear")
      ("limit", po::value<std::size_t>()->default_value(0), "use only the first N pairs (0: all)")
      ("json", po::bool_switch(), "print one JSON object instead of the table")
      ("per-pair", po::value<std::string>(),
       "write a TSV: id method x y theta converged match_us restore_us err_t err_theta cov_xx cov_xy cov_xt "
       "cov_yy cov_yt cov_tt [m, rad, us; m^2, m rad, rad^2]");
  addMatcherOptions(cl, {"interpolation"});  // the methods' interpolation
  addTrajectoryEvalOptions(cl);
  if (!cl.parse(args)) return kExitOk;
  if (cl.has("trajectory")) return runTrajectoryEval(cl);

  std::vector<evaluation::Method> methods;
  try {
    methods = cl.has("methods") ? evaluation::parseMethodList(cl.get<std::string>("methods"))
                                : evaluation::defaultMethods();
  } catch (const evaluation::MethodError& e) {
    throw UsageError(std::string("--methods: ") + e.what());
  }
  const EvalSet set = loadSet(cl);

  // Failures are reported per pair (reason); PCL's console messages would break the progress bar.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  ProgressBar bar;
  evaluation::EvaluationOptions options;
  options.include_guess_row = set.guess_row;
  applyMatcherOptions(cl, options.matcher);
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const auto results = evaluation::evaluateMethods(set.pairs, methods, options);
  const auto summaries = evaluation::summarizeByMethod(results, set.mode == "pairs");
  if (cl.has("per-pair")) writePerPair(cl.get<std::string>("per-pair"), results);
  if (cl.get<bool>("json"))
    printJson(set, summaries);
  else {
    printTable(set, summaries);
    if (set.mode == "pairs" || set.mode == "stationary") printConsistency(summaries);
  }
  if (!set.stats.skipped.empty()) {
    std::fprintf(stderr, "polarscan eval: %zu unreadable input(s) skipped (see the summary)\n",
                 set.stats.skipped.size());
    return kExitSkipped;
  }
  return kExitOk;
}

}  // namespace

POLARSCAN_COMMAND(eval, "evaluate methods on simulated pairs, CARMEN relations, keyframe logs or a stationary bag",
                  runEval);

}  // namespace apps
}  // namespace polarscan
