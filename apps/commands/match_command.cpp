// `polarscan match`: the pose of one scan's sensor in another scan's frame, by PSM or a PCL matcher (issue 2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <polarscan/evaluation/method.h>
#include <polarscan/evaluation/method_runner.h>

#include "cli_options.h"
#include "command_registry.h"
#include "json_writer.h"
#include "matcher_options.h"
#include "scan_files.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

/** \brief --method, --restore and --targets combined into one evaluation::Method. \throws UsageError. */
evaluation::Method matchMethod(const CommandLine& cl) {
  evaluation::Method method;
  try {
    method = evaluation::parseMethod(cl.get<std::string>("method"));
    if (cl.has("targets")) {
      const std::string targets = cl.get<std::string>("targets");
      requireChoice(targets, {"paper", "moved"}, "--targets");
      const evaluation::TargetSource source =
          targets == "moved" ? evaluation::TargetSource::kMoved : evaluation::TargetSource::kPaper;
      if (method.targets == evaluation::TargetSource::kMoved && source != method.targets)
        throw UsageError("--targets paper contradicts --method " + cl.get<std::string>("method"));
      method.targets = source;
    }
    if (cl.has("restore")) {
      const evaluation::Method restored =
          evaluation::parseMethod(evaluation::toString(method.matcher) + "+" + cl.get<std::string>("restore"));
      if (method.restore && method.restore != restored.restore)
        throw UsageError("--restore " + cl.get<std::string>("restore") + " contradicts --method " +
                         cl.get<std::string>("method"));
      method.restore = restored.restore;
      // With --restore and no --targets: the moved targets, which the measurements favour (docs/restoration.md).
      if (!cl.has("targets")) method.targets = evaluation::TargetSource::kMoved;
    }
  } catch (const evaluation::MethodError& e) {
    throw UsageError(std::string("--method/--restore: ") + e.what());
  }
  return method;
}

/** \brief The interpolation of a method with restoration ("linear" of "psm+linear"), else "". */
std::string interpolationName(const evaluation::Method& method) {
  return method.restore ? polarscan::toString(*method.restore) : "";
}

/** \brief "paper" or "moved". */
const char* targetsName(const evaluation::Method& method) {
  return method.targets == evaluation::TargetSource::kMoved ? "moved" : "paper";
}

/** \brief A match timed warm, and the one-time set-up its first call in this process cost. */
struct TimedMatch {
  evaluation::MatchOutcome outcome;  ///< the second (warm) run: match_us and restore_us are its times
  double setup_us = 0.0;             ///< the first run's time minus the second's [us], at least 0
};

/** \brief Runs the match twice: a fresh process pays once for page faults, buffer allocation and lazily
  * built tables, which is not the cost of a match. The runs give the same result (the matchers are
  * deterministic and keep no state between matches that changes it). */
TimedMatch timedMatch(evaluation::MethodRunner& runner, const ScanFile& ref, const ScanFile& cur,
                      const Eigen::Vector3d& guess) {
  const evaluation::MatchOutcome cold = runner.match(ref.cloud, cur.cloud, guess);
  TimedMatch timed{runner.match(ref.cloud, cur.cloud, guess), 0.0};
  const auto total = [](const evaluation::MatchOutcome& o) { return o.match_us + o.restore_us; };
  timed.setup_us = std::max(0.0, total(cold) - total(timed.outcome));
  return timed;
}

/** \brief The covariance as [[xx, xy, xt], [yx, yy, yt], [tx, ty, tt]] (m^2, m rad, rad^2), null entries for
  * matchers without one. */
std::string covarianceJson(const Eigen::Matrix3d& c) {
  std::string rows;
  for (int i = 0; i < 3; ++i)
    rows += std::string(i ? "," : "") + "[" + jsonNumber(c(i, 0)) + "," + jsonNumber(c(i, 1)) + "," +
            jsonNumber(c(i, 2)) + "]";
  return "[" + rows + "]";
}

void printText(const evaluation::Method& method, const TimedMatch& timed) {
  const evaluation::MatchOutcome& r = timed.outcome;
  char line[200];
  std::printf("method      %s\n", evaluation::toString(method.matcher).c_str());
  std::snprintf(line, sizeof line, "x           %.6f m\ny           %.6f m\ntheta       %.6f rad (%.3f deg)\n",
                r.pose.x(), r.pose.y(), r.pose.z(), r.pose.z() * 180.0 / M_PI);
  std::fputs(line, stdout);
  std::printf("converged   %s\n", r.converged ? "yes" : "no");
  if (!r.converged) std::printf("reason      %s\n", r.reason.c_str());
  if (r.covariance.allFinite()) {
    std::snprintf(line, sizeof line, "std         %.4f m, %.4f m, %.4f deg (x, y, theta; covariance in --json)\n",
                  std::sqrt(r.covariance(0, 0)), std::sqrt(r.covariance(1, 1)),
                  std::sqrt(r.covariance(2, 2)) * 180.0 / M_PI);
    std::fputs(line, stdout);
  }
  std::printf("iterations  %d\nmatch_us    %.1f\nsetup_us    %.1f\n", r.iterations, r.match_us, timed.setup_us);
  const bool restores = method.restore || method.targets == evaluation::TargetSource::kMoved;
  if (method.restore) std::printf("restore     %s\n", interpolationName(method).c_str());
  if (restores) std::printf("restore_us  %.1f\ntargets     %s\n", r.restore_us, targetsName(method));
}

std::string jsonOutcome(const evaluation::Method& method, const TimedMatch& timed) {
  const evaluation::MatchOutcome& r = timed.outcome;
  JsonObject json;
  json.addString("method", evaluation::toString(method.matcher))
      .addNumber("x", r.pose.x())
      .addNumber("y", r.pose.y())
      .addNumber("theta", r.pose.z())
      .addBool("converged", r.converged)
      .addInteger("iterations", r.iterations)
      .addNumber("match_us", r.match_us)
      .addNumber("setup_us", timed.setup_us)
      .addRaw("covariance", covarianceJson(r.covariance));
  if (!r.converged) json.addString("reason", r.reason);
  if (method.restore) json.addString("restore", interpolationName(method));
  if (method.restore || method.targets == evaluation::TargetSource::kMoved)
    json.addNumber("restore_us", r.restore_us).addString("targets", targetsName(method));
  return json.str();
}

int runMatch(const std::vector<std::string>& args) {
  CommandLine cl("match",
                 "REF CUR [--method psm|icp|icp2d|ndt2d] [--guess x,y,theta] [--restore INTERP] [--targets paper|moved] "
                 "[--max-range M] [--sensor S] [--config FILE] [--PARAMETER VALUE] [--json]",
                 "Matches scan CUR against scan REF and prints the pose of CUR's sensor in REF's frame (x, y in\n"
                 "metres, theta in radians), whether the match converged, its covariance, the iterations, the\n"
                 "match time (match_us: a warm run, the match itself) and what the first call in this process\n"
                 "cost on top (setup_us: page faults, buffers, lazily built tables; the match runs twice).\n"
                 "Exit status: 0 converged, 1 not converged, 2 bad input or usage.");
  cl.positional("REF", "reference scan (PCD, one point per beam, NaN for no return)")
      .positional("CUR", "current scan (PCD)");
  cl.options()
      ("method", po::value<std::string>()->default_value("psm"),
       "psm (Polar Scan Matching), icp (PCL ICP), icp2d (ICP with TransformationEstimation2D), "
       "ndt2d (PCL NDT 2D); MATCHER[+INTERP][+moved] (e.g. psm+linear, psm+moved) is accepted as well")
      ("guess", po::value<std::string>()->default_value("0,0,0"), "initial pose x,y,theta [m,m,rad]")
      ("restore", po::value<std::string>(),
       "run scan restoration (Lee et al. 2013) on both scans first: linear|nearest|polynomial|cartesian")
      ("targets", po::value<std::string>(),
       "restoration targets: moved (the default with --restore: returns the other scan saw through after a "
       "first match; removed, or restored with --restore) or paper (Eqs. 13-14, each scan on its own)")
      ("json", po::bool_switch(), "print one JSON object: method x y theta converged iterations match_us "
                                  "setup_us covariance (3x3: x, y, theta [m^2, rad^2]; null without one) (+ reason on "
                                  "failure, + restore_us with --restore or +moved, + restore, + targets)");
  addMatcherOptions(cl, {"interpolation"});  // the method's interpolation (--restore)
  if (!cl.parse(args)) return kExitOk;

  const evaluation::Method method = matchMethod(cl);
  const auto guess = parsePose(cl.get<std::string>("guess"), "--guess");
  const ScanFile ref = loadScanFile(cl.get<std::string>("REF"), "REF");
  const ScanFile cur = loadScanFile(cl.get<std::string>("CUR"), "CUR");

  evaluation::MatcherConfig config;
  applyMatcherOptions(cl, config);
  evaluation::MethodRunner runner(method, config);
  const TimedMatch timed = timedMatch(runner, ref, cur, Eigen::Vector3d(guess[0], guess[1], guess[2]));
  if (cl.get<bool>("json"))
    std::cout << jsonOutcome(method, timed) << std::endl;
  else
    printText(method, timed);
  return timed.outcome.converged ? kExitOk : kExitNotConverged;
}

}  // namespace

POLARSCAN_COMMAND(match, "match two scans (PSM, ICP, ICP2D, NDT2D), optionally after restoration", runMatch);

}  // namespace apps
}  // namespace polarscan
