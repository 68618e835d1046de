#include "trajectory_eval.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <polarscan/io/relations.h>
#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/trajectory.h>
#include <polarscan/slam/trajectory_metrics.h>

#include "command_registry.h"
#include "json_writer.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

JsonObject statisticsJson(const slam::ErrorStatistics& s) {
  JsonObject json;
  json.addInteger("count", static_cast<std::int64_t>(s.count))
      .addNumber("mean_t_m", s.mean_translation)
      .addNumber("std_t_m", s.std_translation)
      .addNumber("max_t_m", s.max_translation)
      .addNumber("mean_r_deg", kRadToDeg * s.mean_rotation)
      .addNumber("std_r_deg", kRadToDeg * s.std_rotation);
  return json;
}

void printStatistics(const char* label, const slam::ErrorStatistics& s) {
  std::printf("%-12s %8zu %10.3f %10.3f %10.3f %10.4f %10.4f\n", label, s.count, 100.0 * s.mean_translation,
              100.0 * s.std_translation, 100.0 * s.max_translation, kRadToDeg * s.mean_rotation,
              kRadToDeg * s.std_rotation);
}

int relations(const CommandLine& cl, const slam::Trajectory& trajectory, const std::string& path) {
  const std::string file = cl.get<std::string>("relations");
  requireInputFile(file, "--relations");
  const auto all = io::readRelations(file);
  const slam::RelationEvaluation r = slam::evaluateRelations(trajectory, all);
  if (r.errors.empty()) throw UsageError(path + ": no relation of " + file + " has both its times in the trajectory");
  if (cl.get<bool>("json")) {
    JsonObject json;
    json.addString("trajectory", path).addString("relations", file)
        .addInteger("missing", static_cast<std::int64_t>(r.missing))
        .addRaw("errors", statisticsJson(r.statistics).str());
    std::cout << json.str() << std::endl;
    return kExitOk;
  }
  std::printf("# trajectory %s against %s: %zu of %zu relations (%zu with a time not in the trajectory)\n",
              path.c_str(), file.c_str(), r.errors.size(), all.size(), r.missing);
  std::printf("# Kuemmerle et al. 2009: |t_est - t_true| and |theta_est - theta_true| of each relation\n");
  std::printf("%-12s %8s %10s %10s %10s %10s %10s\n", "metric", "count", "mean_t_cm", "std_t_cm", "max_t_cm",
              "mean_r_deg", "std_r_deg");
  printStatistics("relations", r.statistics);
  return kExitOk;
}

int keyframes(const CommandLine& cl, const slam::Trajectory& trajectory, const std::string& path) {
  const std::string file = cl.get<std::string>("keyframes");
  requireInputFile(file, "--keyframes");
  const slam::ScanLog log = slam::readKeyframeScans(file);
  std::vector<slam::Pose2> estimate, truth;
  // Paired by order when the counts agree (some logs print times with 6 significant digits: 1.13486e+09),
  // else by time.
  const bool by_order = trajectory.poses.size() == log.scans.size();
  for (std::size_t k = 0; k < log.scans.size(); ++k) {
    const long i = by_order ? static_cast<long>(k) : io::findNearestTimestamp(trajectory.times, log.scans[k].frame.timestamp);
    if (i < 0) continue;
    estimate.push_back(trajectory.poses[i]);
    truth.push_back(*log.scans[k].reference);
  }
  if (estimate.size() < 2)
    throw UsageError(path + ": fewer than two keyframes of " + file + " have a pose in the trajectory");
  const slam::AbsoluteTrajectoryError ate = slam::absoluteTrajectoryError(estimate, truth);
  const slam::ErrorStatistics rpe = slam::relativePoseError(estimate, truth);
  if (cl.get<bool>("json")) {
    JsonObject a;
    a.addNumber("rmse_m", ate.rmse).addNumber("mean_m", ate.mean).addNumber("max_m", ate.max);
    JsonObject json;
    json.addString("trajectory", path).addString("keyframes", file)
        .addInteger("poses", static_cast<std::int64_t>(estimate.size()))
        .addRaw("ate", a.str()).addRaw("rpe", statisticsJson(rpe).str());
    std::cout << json.str() << std::endl;
    return kExitOk;
  }
  std::printf("# trajectory %s against the GMapping-corrected poses of %s: %zu of %zu keyframes\n", path.c_str(),
              file.c_str(), estimate.size(), log.scans.size());
  std::printf("ate_rmse_m %.4f\nate_mean_m %.4f\nate_max_m  %.4f\n", ate.rmse, ate.mean, ate.max);
  std::printf("%-12s %8s %10s %10s %10s %10s %10s\n", "metric", "count", "mean_t_cm", "std_t_cm", "max_t_cm",
              "mean_r_deg", "std_r_deg");
  printStatistics("rpe", rpe);
  return kExitOk;
}
}  // namespace

void addTrajectoryEvalOptions(CommandLine& cl) {
  cl.options()("trajectory", po::value<std::string>(),
               "evaluate a trajectory (t x y theta per line, as polarscan odometry/slam write it) instead of "
               "methods: against --relations REL (all relations, Kuemmerle metric) or --keyframes LOG (ATE, RPE)");
}

int runTrajectoryEval(const CommandLine& cl) {
  const std::string path = cl.get<std::string>("trajectory");
  requireInputFile(path, "--trajectory");
  if (cl.has("relations") == cl.has("keyframes"))
    throw UsageError("--trajectory needs exactly one of --relations REL, --keyframes LOG");
  if (cl.has("log") || cl.has("pairs") || cl.has("bag"))
    throw UsageError("--trajectory takes no --log, --pairs or --bag (the trajectory holds the poses)");
  const slam::Trajectory trajectory = slam::readTrajectoryTsv(path);
  return cl.has("relations") ? relations(cl, trajectory, path) : keyframes(cl, trajectory, path);
}

}  // namespace apps
}  // namespace polarscan
