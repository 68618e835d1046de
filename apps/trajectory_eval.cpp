#include "trajectory_eval.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <polarscan/io/relations.h>
#include <polarscan/parameters/slam_options.h>
#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/map_consistency.h>
#include <polarscan/slam/trajectory.h>
#include <polarscan/slam/trajectory_metrics.h>

#include "command_registry.h"
#include "json_writer.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

/** The --scan-timing of `polarscan slam` (parameters/slam_options.h), which --consistency deskews with. */
const parameters::SlamOption& scanTiming() { return parameters::findSlamOption("scan_timing"); }

slam::ScanTiming scanTimingOption(const CommandLine& cl) {
  const std::string flag = scanTiming().flag();
  std::vector<parameters::Assignment> given;
  if (cl.has(flag)) given.push_back({"slam", scanTiming().name, cl.get<std::string>(flag), "--" + flag});
  try {
    return parameters::slamSettings(evaluation::MatcherConfig(), given, false).slam.odometry.timing;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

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

/** \brief The map consistency (slam::mapConsistency) of the scans `points` placed by each of `poses`, a row
  * each. */
void printConsistencyTable(const std::vector<std::vector<Eigen::Vector2d>>& points,
                           const std::vector<std::pair<const char*, const std::vector<slam::Pose2>*>>& poses) {
  std::printf("# mean distance of each scan's returns to the lines of its 3 + 3 neighbours' map, all placed by\n"
              "# the same poses (the returns within 10 cm of a line: matched%%); and the mean shift of each scan's\n"
              "# pose when refined against that map (point-to-line, from its pose)\n");
  std::printf("%-12s %8s %12s %10s %10s %10s %8s\n", "poses", "scans", "mean_mm", "matched%", "shift_mm", "shift_deg",
              "refined");
  for (const auto& [label, placed] : poses) {
    const slam::MapConsistency m = slam::mapConsistency(points, *placed);
    std::printf("%-12s %8zu %12.3f %10.1f %10.2f %10.3f %8zu\n", label, m.scans, 1000.0 * m.mean_distance,
                100.0 * static_cast<double>(m.matched) / static_cast<double>(std::max<std::size_t>(m.returns, 1)),
                1000.0 * m.mean_shift_translation, m.mean_shift_rotation * 180.0 / M_PI, m.refined);
  }
}

/** \brief The map consistency of `trajectory` and of the chained local relations on the chain's scans. */
void printConsistency(const CommandLine& cl, const slam::Trajectory& trajectory,
                      const std::vector<io::Relation>& relations) {
  const std::string file = cl.get<std::string>("consistency");
  requireInputFile(file, "--consistency");
  const slam::ScanLog log = slam::readCarmenScans(file);
  const slam::ScanTiming timing = scanTimingOption(cl);
  std::vector<double> log_times;
  for (const auto& s : log.scans) log_times.push_back(s.frame.timestamp);
  const slam::Trajectory chain = slam::chainRelations(relations);
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<slam::Pose2> estimated, chained;
  for (std::size_t c = 0; c < chain.times.size(); ++c) {
    const long scan = io::findNearestTimestamp(log_times, chain.times[c]);
    const long i = io::findNearestTimestamp(trajectory.times, chain.times[c]);
    if (scan < 0 || i < 0) continue;
    // Deskewed with the trajectory's velocity there (central difference).
    slam::Pose2 velocity = slam::Pose2::Zero();
    if (i > 0 && i + 1 < static_cast<long>(trajectory.poses.size())) {
      const double dt = trajectory.times[i + 1] - trajectory.times[i - 1];
      if (dt > 0.0) velocity = slam::between(trajectory.poses[i - 1], trajectory.poses[i + 1]) / dt;
    }
    points.push_back(slam::deskewedPoints(log.scans[scan].frame.scan, velocity, timing, 20.0));
    estimated.push_back(trajectory.poses[i]);
    chained.push_back(chain.poses[c]);
  }
  std::printf("# map consistency on the %zu scans the local relations chain (of %zu)\n", points.size(),
              chain.times.size());
  printConsistencyTable(points, {{"trajectory", &estimated}, {"relations", &chained}});
}

int relations(const CommandLine& cl, const slam::Trajectory& trajectory, const std::string& path) {
  const std::string file = cl.get<std::string>("relations");
  requireInputFile(file, "--relations");
  const auto all = io::readRelations(file);
  slam::RelationEvaluation r;
  try {
    r = slam::evaluateRelations(trajectory, all);
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + ": " + e.what());
  }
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
  // The local relations (scans at most 2 s apart, as evaluation::relationPairs) and the long ones.
  std::vector<evaluation::PoseError> local, far;
  for (std::size_t e = 0; e < r.errors.size(); ++e) {
    const io::Relation& relation = all[r.relation_index[e]];
    (std::abs(relation.t2 - relation.t1) <= 2.0 ? local : far).push_back(r.errors[e]);
  }
  printStatistics("local", slam::errorStatistics(local));
  printStatistics("long", slam::errorStatistics(far));
  if (cl.has("consistency")) printConsistency(cl, trajectory, all);
  return kExitOk;
}

int keyframes(const CommandLine& cl, const slam::Trajectory& trajectory, const std::string& path) {
  const std::string file = cl.get<std::string>("keyframes");
  requireInputFile(file, "--keyframes");
  if (cl.has("consistency") && cl.get<std::string>("consistency") != file)
    throw UsageError("--consistency with --keyframes LOG takes the same LOG (its scans are the keyframes)");
  const slam::ScanLog log = slam::readKeyframeScans(file);
  std::vector<double> log_times;
  for (const auto& s : log.scans) log_times.push_back(s.frame.timestamp);
  // By time where it can pair them; five of the eight Radish logs print times with 6 significant digits
  // (1.13486e+09), and their keyframes are paired by scan index.
  slam::ScanPoses paired;
  try {
    paired = slam::associateScans(trajectory, log_times);
  } catch (const std::invalid_argument& e) {
    throw UsageError(path + " against " + file + ": " + e.what());
  }
  std::vector<slam::Pose2> estimate, truth;
  for (std::size_t k = 0; k < log.scans.size(); ++k) {
    if (paired.pose[k] < 0) continue;
    estimate.push_back(trajectory.poses[paired.pose[k]]);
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
        .addString("paired", paired.reason)
        .addRaw("ate", a.str()).addRaw("rpe", statisticsJson(rpe).str());
    std::cout << json.str() << std::endl;
    return kExitOk;
  }
  std::printf("# trajectory %s against the GMapping-corrected poses of %s: %zu of %zu keyframes, paired %s\n",
              path.c_str(), file.c_str(), estimate.size(), log.scans.size(), paired.reason.c_str());
  std::printf("ate_rmse_m %.4f\nate_mean_m %.4f\nate_max_m  %.4f\n", ate.rmse, ate.mean, ate.max);
  std::printf("%-12s %8s %10s %10s %10s %10s %10s\n", "metric", "count", "mean_t_cm", "std_t_cm", "max_t_cm",
              "mean_r_deg", "std_r_deg");
  printStatistics("rpe", rpe);
  if (cl.has("consistency")) {
    std::vector<std::vector<Eigen::Vector2d>> points;
    for (std::size_t k = 0; k < log.scans.size(); ++k)
      if (paired.pose[k] >= 0)
        points.push_back(slam::deskewedPoints(log.scans[k].frame.scan, slam::Pose2::Zero(), slam::ScanTiming(), 20.0));
    std::printf("# map consistency on the %zu keyframes\n", points.size());
    printConsistencyTable(points, {{"trajectory", &estimate}, {"reference", &truth}});
  }
  return kExitOk;
}
}  // namespace

void addTrajectoryEvalOptions(CommandLine& cl) {
  cl.options()("trajectory", po::value<std::string>(),
               "evaluate a trajectory (t x y theta scan per line, as polarscan odometry/slam write it; t x y theta "
               "read too) instead of methods: against --relations REL (all relations, Kuemmerle metric) or "
               "--keyframes LOG (ATE, RPE; paired by time, or by scan index where the times repeat or go back)")
      ("consistency", po::value<std::string>(),
       "with --trajectory and --relations: the CARMEN LOG of the scans; with --keyframes LOG: the same LOG; also "
       "print how consistently the trajectory and the chained local relations (or the log's reference poses) "
       "lay the scans on each other (mean point-to-line distance)");
  cl.options()(scanTiming().flag().c_str(), po::value<std::string>(), scanTiming().describe().c_str());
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
