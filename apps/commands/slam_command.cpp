// `polarscan odometry` and `polarscan slam`: a trajectory (and a map) from a CARMEN log, a Radish keyframe
// log or a ROS bag (issue 9).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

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

/** \brief NAME.pgm + NAME.yaml, NAME.png, NAME.svg of `grid`: occupied cells, the trajectory `path` and the
  * closures (pairs of positions). */
void writeMaps(const std::string& dir, const std::string& name, const slam::OccupancyGrid& grid,
               const std::vector<slam::Pose2>& path,
               const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& closures) {
  slam::writeMapPgm(dir + "/" + name + ".pgm", grid);
  slam::writeMapYaml(dir + "/" + name + ".yaml", name + ".pgm", grid);
  slam::writeMapPng(dir + "/" + name + ".png", grid);

  std::vector<Eigen::Vector2d> occupied, positions;
  const int stride = std::max(1, static_cast<int>(std::lround(0.1 / grid.resolution())));
  for (int y = 0; y < grid.height(); y += stride)
    for (int x = 0; x < grid.width(); x += stride)
      if (grid.observed(x, y) && grid.probability(x, y) > 0.65)
        occupied.push_back(grid.origin() + grid.resolution() * Eigen::Vector2d(x + 0.5, y + 0.5));
  for (const slam::Pose2& p : path) positions.push_back(p.head<2>());
  std::vector<Eigen::Vector2d> all = occupied;
  all.insert(all.end(), positions.begin(), positions.end());
  SvgCanvas svg = SvgCanvas::fitting(all, 1.0, 20.0);
  svg.grid(5.0);
  for (const auto& p : occupied) svg.dot(p, 0.8, "#333");
  svg.polyline(positions, "#1f77b4", 1.5);
  for (const auto& c : closures) svg.line(c.first, c.second, kHighlightColour, 0.8);
  svg.caption(10, 16, "occupied cells (grey), trajectory (blue), accepted loop closures (red); grid 5 m");
  svg.save(dir + "/" + name + ".svg");
}

/** \brief The SLAM map (map.*) from the optimised keyframes; with --reference-map also reference_map.* from
  * the log's reference poses of every scan (GMapping's corrected poses of a keyframe log), same writer. */
void writeMaps(const std::string& dir, const parameters::SlamSettings& settings, const slam::Slam& slam,
               const slam::ScanLog& log) {
  const std::vector<slam::Keyframe>& keyframes = slam.keyframes();
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> closures;
  for (const slam::LoopClosure& c : slam.closures())
    closures.emplace_back(keyframes[c.constraint.from].pose.head<2>(), keyframes[c.constraint.to].pose.head<2>());
  writeMaps(dir, "map", slam::keyframeMap(slam, settings.map), slam.trajectory(), closures);
  if (!settings.reference_map) return;
  std::vector<slam::Pose2> poses;
  for (const slam::LoggedScan& s : log.scans) poses.push_back(*s.reference);  // run() checked that every scan has one
  writeMaps(dir, "reference_map", slam::referenceMap(log, settings.map), poses, {});
}

void printSummary(const slam::ScanLog& log, const slam::Slam& slam, double total_seconds, const std::string& dir,
                  bool closures) {
  const slam::SlamTiming& t = slam.timing();
  std::printf("input        %s\nscans        %zu\nkeyframes    %zu\nfailed       %zu matches (the prior stands)\n"
              "outvoted     %zu matches by the odometry and constant velocity (the odometry stands)\n"
              "disputed     %zu matches by the odometry that the map could not settle (the odometry stands)\n"
              "fused        %zu matches with the log's odometry\nrefined      %zu matches against the local map\n"
              "wide basin   %zu scans started from the correlative search, %zu without odometry from its lost-track window, "
              "%zu placed on the map where PSM failed\n",
              log.source.c_str(), log.scans.size(), slam.keyframes().size(), slam.odometry().failedMatches(),
              slam.odometry().outvotedMatches(), slam.odometry().disputedMatches(), slam.odometry().fusedMatches(), slam.odometry().refinedMatches(),
              slam.odometry().wideBasinMoves(), slam.odometry().widenedMatches(), slam.odometry().placedOnMap());
  const slam::NoiseScale &o = slam.odometry().odometryNoise(), &c = slam.odometry().constantVelocityNoise();
  std::printf("noise scale  odometry x%.2f translation, x%.2f rotation (%zu samples); constant velocity x%.2f, "
              "x%.2f (%zu samples)\n",
              o.translation(), o.rotation(), o.samples(), c.translation(), c.rotation(), c.samples());
  if (log.saturation) std::printf("saturation   %s\n", io::describe(*log.saturation).c_str());
  if (closures) {
    const slam::LoopClosureStats& s = slam.closureStats();
    std::printf("closures     %zu accepted of %zu candidates (%zu placed through a confirmed closure), %zu searched by "
                "branch and bound (rejected: %zu score, %zu not converged, %zu residual, %zu overlap, %zu covariance, "
                "%zu inconsistent; %zu matches; %zu refined, %zu verified by the local map where PSM failed)\n",
                s.accepted, s.candidates, s.shortcuts, s.searches, s.score, s.not_converged, s.residual, s.overlap,
                s.covariance, s.inconsistent, s.matches, s.refined, s.by_map);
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
                            "DIR/trajectory.tsv (t x y theta scan: time, pose and scan index per scan),\n"
                            "DIR/trajectory.tum, the occupancy grid DIR/map.pgm + DIR/map.yaml (ROS map_server),\n"
                            "DIR/map.png and DIR/map.svg (with the trajectory and the accepted closures). Where the\n"
                            "log's timestamps repeat or go back, scan order stands in for time (said on stderr).\n"
                            "Exit status: 0 done, 2 bad input or usage."
                          : "Keyframe odometry: every scan matched against the current keyframe from the log's\n"
                            "odometry (else constant velocity). Writes DIR/trajectory.tsv (t x y theta scan: time,\n"
                            "pose and scan index per scan; the first scan at the log's first pose, or at the origin)\n"
                            "and DIR/trajectory.tum; with the log's odometry also DIR/log_odometry.tsv. Where the\n"
                            "log's timestamps repeat or go back, scan order stands in for time (said on stderr).\n"
                            "Exit status: 0 done, 2 bad input or usage.");
  addInputOptions(cl, closures);
  if (!cl.parse(args)) return kExitOk;
  parameters::SlamSettings settings = slamSettings(cl, closures);
  const std::string dir = outputDirectory(cl);
  const slam::ScanLog log = readInput(cl);
  if (closures && settings.reference_map) {
    try {
      slam::requireReferencePoses(log);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--reference-map: ") + e.what());
    }
  }
  const slam::TimestampCheck clock = slam::checkTimestamps(log);
  if (!clock.usable()) {
    settings.slam.odometry.use_timestamps = false;
    std::fprintf(stderr,
                 "polarscan %s: %s: %s; scan order is used instead (constant velocity per scan, no deskewing; "
                 "trajectory.tsv keys each pose by its scan index, trajectory.tum is timed by it)\n",
                 name, log.source.c_str(), clock.describe().c_str());
  }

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
  if (closures) writeMaps(dir, settings, slam, log);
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
