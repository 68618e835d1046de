// `polarscan odometry` and `polarscan slam`: a trajectory (and a map) from a CARMEN log, a Radish keyframe
// log or a ROS bag (issue 9).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <pcl/console/print.h>

#include <polarscan/parameters/slam_options.h>
#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/map_files.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/slam.h>
#include <polarscan/slam/trajectory.h>

#include "cli_options.h"
#include "command_registry.h"
#include "matcher_options.h"
#include "progress_bar.h"
#include "svg_writer.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

void addInputOptions(CommandLine& cl, bool closures) {
  cl.positional("LOG", "CARMEN log (FLASER/ROBOTLASER1, plain or .gz); or give --bag or --keyframes", false);
  cl.options()
      ("bag", po::value<std::string>(), "ROS 1 bag instead of LOG (no odometry: constant velocity)")
      ("topic", po::value<std::string>(), "sensor_msgs/LaserScan topic of --bag")
      ("keyframes", po::value<std::string>(),
       "GMapping-corrected Radish log instead of LOG: its keyframes, with the raw odometry as prior")
      ("out", po::value<std::string>(), "output directory (created)")
      ("quiet", po::bool_switch(), "no summary on stdout");
  // The options of parameters/slam_options.h, which the Python keywords share.
  for (const parameters::SlamOption* o : parameters::slamOptions(closures)) {
    if (o->is_switch)
      cl.options()(o->flag().c_str(), po::bool_switch(), o->describe().c_str());
    else
      cl.options()(o->flag().c_str(), po::value<std::string>(), o->describe().c_str());
  }
  addMatcherOptions(cl);
}

slam::ScanLog readInput(const CommandLine& cl) {
  const int inputs = cl.has("LOG") + cl.has("bag") + cl.has("keyframes");
  if (inputs != 1) throw UsageError("give exactly one of LOG, --bag BAG --topic T, --keyframes LOG");
  if (cl.has("bag")) {
    if (!cl.has("topic")) throw UsageError("--bag needs --topic T");
    requireInputFile(cl.get<std::string>("bag"), "--bag");
    return slam::readBagScans(cl.get<std::string>("bag"), cl.get<std::string>("topic"));
  }
  if (cl.has("keyframes")) {
    requireInputFile(cl.get<std::string>("keyframes"), "--keyframes");
    return slam::readKeyframeScans(cl.get<std::string>("keyframes"));
  }
  requireInputFile(cl.get<std::string>("LOG"), "LOG");
  return slam::readCarmenScans(cl.get<std::string>("LOG"));
}

/** \brief The settings of the flags given: the matcher's (--config, the parameter table's flags) and the options'.
  * \throws UsageError naming the flag, or the parameter out of range. */
parameters::SlamSettings slamSettings(const CommandLine& cl, bool closures) {
  evaluation::MatcherConfig matcher;
  applyMatcherOptions(cl, matcher);
  std::vector<parameters::Assignment> given;
  for (const parameters::SlamOption* o : parameters::slamOptions(closures)) {
    const std::string flag = o->flag();
    if (o->is_switch ? cl.get<bool>(flag) : cl.has(flag))
      given.push_back({"slam", o->name, o->is_switch ? "true" : cl.get<std::string>(flag), "--" + flag});
  }
  try {
    return parameters::slamSettings(matcher, given, closures);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

std::string outputDirectory(const CommandLine& cl) {
  if (!cl.has("out")) throw UsageError("--out DIR is required");
  const std::string dir = cl.get<std::string>("out");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("--out: cannot create directory '" + dir + "': " + ec.message());
  return dir;
}

slam::Trajectory timed(const slam::ScanLog& log, const std::vector<slam::Pose2>& poses) {
  slam::Trajectory t;
  for (const auto& s : log.scans) t.times.push_back(s.frame.timestamp);
  t.poses = poses;
  return t;
}

/** \brief map.pgm + map.yaml, map.png, map.svg (occupied cells, trajectory, accepted closures). */
void writeMaps(const std::string& dir, const slam::OccupancyGridConfig& grid_config, const slam::Slam& slam) {
  const slam::OccupancyGrid grid = slam::keyframeMap(slam, grid_config);
  slam::writeMapPgm(dir + "/map.pgm", grid);
  slam::writeMapYaml(dir + "/map.yaml", "map.pgm", grid);
  slam::writeMapPng(dir + "/map.png", grid);

  std::vector<Eigen::Vector2d> occupied, path;
  const int stride = std::max(1, static_cast<int>(std::lround(0.1 / grid.resolution())));
  for (int y = 0; y < grid.height(); y += stride)
    for (int x = 0; x < grid.width(); x += stride)
      if (grid.observed(x, y) && grid.probability(x, y) > 0.65)
        occupied.push_back(grid.origin() + grid.resolution() * Eigen::Vector2d(x + 0.5, y + 0.5));
  for (const slam::Pose2& p : slam.trajectory()) path.push_back(p.head<2>());
  std::vector<Eigen::Vector2d> all = occupied;
  all.insert(all.end(), path.begin(), path.end());
  SvgCanvas svg = SvgCanvas::fitting(all, 1.0, 20.0);
  svg.grid(5.0);
  for (const auto& p : occupied) svg.dot(p, 0.8, "#333");
  svg.polyline(path, "#1f77b4", 1.5);
  const std::vector<slam::Keyframe>& keyframes = slam.keyframes();
  for (const slam::LoopClosure& c : slam.closures())
    svg.line(keyframes[c.constraint.from].pose.head<2>(), keyframes[c.constraint.to].pose.head<2>(), kHighlightColour,
             0.8);
  svg.caption(10, 16, "occupied cells (grey), trajectory (blue), accepted loop closures (red); grid 5 m");
  svg.save(dir + "/map.svg");
}

void printSummary(const slam::ScanLog& log, const slam::Slam& slam, double total_seconds, const std::string& dir,
                  bool closures) {
  const slam::SlamTiming& t = slam.timing();
  std::printf("input        %s\nscans        %zu\nkeyframes    %zu\nfailed       %zu matches (the prior stands)\n"
              "outvoted     %zu matches by the odometry and constant velocity (the odometry stands)\n"
              "fused        %zu matches with the log's odometry\nrefined      %zu matches against the local map\n",
              log.source.c_str(), log.scans.size(), slam.keyframes().size(), slam.odometry().failedMatches(),
              slam.odometry().outvotedMatches(), slam.odometry().fusedMatches(), slam.odometry().refinedMatches());
  if (closures) {
    const slam::LoopClosureStats& s = slam.closureStats();
    std::printf("closures     %zu accepted of %zu candidates (rejected: %zu not converged, %zu residual, %zu overlap, "
                "%zu covariance, %zu inconsistent; %zu matches; %zu refined)\n",
                s.accepted, s.candidates, s.not_converged, s.residual, s.overlap, s.covariance, s.inconsistent,
                s.matches, s.refined);
    std::printf("optimised    %zu times\n", slam.optimizations());
  }
  std::printf("time         %.3f s total: matching %.3f s (%.0f scans/s), loop search %.3f s, optimisation %.3f s\n",
              total_seconds, t.matching, static_cast<double>(log.scans.size()) / std::max(t.matching, 1e-9),
              t.loop_search, t.optimization);
  std::printf("written      %s/trajectory.tsv, trajectory.tum%s\n", dir.c_str(),
              closures ? ", map.pgm, map.yaml, map.png, map.svg" : "");
}

int run(const std::vector<std::string>& args, bool closures) {
  const char* name = closures ? "slam" : "odometry";
  CommandLine cl(name,
                 "(LOG | --bag BAG --topic T | --keyframes LOG) --out DIR [--matcher M] [--keyframe-distance M] "
                 "[--keyframe-angle DEG]" + std::string(closures ? " [--search-radius M] [--max-candidates N]" : ""),
                 closures ? "Keyframe odometry plus loop closures in a Ceres pose graph (docs/slam.md). Writes\n"
                            "DIR/trajectory.tsv (t x y theta per scan), DIR/trajectory.tum, the occupancy grid\n"
                            "DIR/map.pgm + DIR/map.yaml (ROS map_server), DIR/map.png and DIR/map.svg (with the\n"
                            "trajectory and the accepted closures). Exit status: 0 done, 2 bad input or usage."
                          : "Keyframe odometry: every scan matched against the current keyframe from the log's\n"
                            "odometry (else constant velocity). Writes DIR/trajectory.tsv (t x y theta per scan; the\n"
                            "first scan at the log's first pose, or at the origin) and DIR/trajectory.tum; with the\n"
                            "log's odometry also DIR/log_odometry.tsv. Exit status: 0 done, 2 bad input or usage.");
  addInputOptions(cl, closures);
  if (!cl.parse(args)) return kExitOk;
  const parameters::SlamSettings settings = slamSettings(cl, closures);
  const std::string dir = outputDirectory(cl);
  const slam::ScanLog log = readInput(cl);

  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const auto start = std::chrono::steady_clock::now();
  slam::Slam slam(settings.slam);
  slam.setOrigin(log.origin);
  ProgressBar bar("scans");
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    slam.add(log.scans[i].frame);
    bar.update(i + 1, log.scans.size());
  }
  slam.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const slam::Trajectory trajectory = timed(log, slam.trajectory());
  slam::writeTrajectoryTsv(dir + "/trajectory.tsv", trajectory);
  slam::writeTrajectoryTum(dir + "/trajectory.tum", trajectory);
  if (!closures && !log.scans.empty() && log.scans.front().frame.odometry) {
    std::vector<slam::Pose2> odometry;
    for (const auto& s : log.scans) odometry.push_back(s.frame.odometry ? *s.frame.odometry : slam::Pose2::Constant(NAN));
    if (std::all_of(odometry.begin(), odometry.end(), [](const slam::Pose2& p) { return p.allFinite(); }))
      slam::writeTrajectoryTsv(dir + "/log_odometry.tsv", timed(log, odometry));
  }
  if (closures) writeMaps(dir, settings.map, slam);
  if (!cl.get<bool>("quiet")) printSummary(log, slam, seconds, dir, closures);
  return kExitOk;
}

int runOdometry(const std::vector<std::string>& args) { return run(args, false); }
int runSlam(const std::vector<std::string>& args) { return run(args, true); }

}  // namespace

POLARSCAN_COMMAND(odometry, "keyframe odometry of a log or bag: trajectory.tsv and trajectory.tum", runOdometry);
POLARSCAN_COMMAND(slam, "odometry plus loop closures in a pose graph: trajectory and occupancy grid map", runSlam);

}  // namespace apps
}  // namespace polarscan
