// `polarscan odometry` and `polarscan slam`: a trajectory (and a map) from a CARMEN log, a Radish keyframe
// log or a ROS bag (issue 9).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <pcl/console/print.h>

#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/map_files.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/slam.h>
#include <polarscan/slam/timestamps.h>
#include <polarscan/slam/trajectory.h>

#include "cli_options.h"
#include "command_registry.h"
#include "matcher_options.h"
#include "progress_bar.h"
#include "svg_writer.h"
#include "trajectory_eval.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

void addInputOptions(CommandLine& cl) {
  cl.positional("LOG", "CARMEN log (FLASER/ROBOTLASER1, plain or .gz); or give --bag or --keyframes", false);
  cl.options()
      ("bag", po::value<std::string>(), "ROS 1 bag instead of LOG (no odometry: constant velocity)")
      ("topic", po::value<std::string>(), "sensor_msgs/LaserScan topic of --bag")
      ("keyframes", po::value<std::string>(),
       "GMapping-corrected Radish log instead of LOG: its keyframes, with the raw odometry as prior")
      ("out", po::value<std::string>(), "output directory (created)")
      ("matcher", po::value<std::string>()->default_value("psm"),
       "psm | psm+moved (the robust pipeline: remove what moved, rematch) | psm+linear+moved (restore it, linear interpolation)")
      ("keyframe-distance", po::value<double>()->default_value(0.3), "new keyframe after this distance [m]")
      ("keyframe-angle", po::value<double>()->default_value(10.0), "new keyframe after this turn [deg]")
      ("odometry-noise", po::value<std::string>()->default_value("0.005,0.02,1,0.1"),
       "wheel odometry noise T,TM,R,RR: sigma_t = T + TM * distance [m], sigma_theta = R [deg] + RR * turn "
       "(fused with each match within a 3-dof chi^2 gate of 11.34)")
      ("no-odometry-fusion", po::bool_switch(), "use the log's odometry as motion prior only, never fuse it")
      ("match-outlier-gate", po::value<double>()->default_value(5.99),
       "a match whose translation is farther than this from the odometry's and from constant velocity's is "
       "outvoted and the odometry stands [chi^2, 2 dof]; inf: never")
      ("refine-keyframes", po::value<std::size_t>()->default_value(5),
       "refine every match against a local map of this many keyframes (point-to-line; 0: PSM alone)")
      ("no-wide-basin", po::bool_switch(),
       "start PSM from the motion prior, without the correlative search against the last keyframes")
      ("wide-basin-vote", po::value<double>()->default_value(slam::WideBasinConfig().vote_margin),
       "a match that agrees with the wide basin's pose is not outvoted by the odometry and constant velocity "
       "where it scores this much more on the map than the motion prior [fraction]; inf: never")
      ("wide-basin-penalty", po::value<double>()->default_value(slam::WideBasinConfig::defaultMatcher().translation_penalty),
       "the wide basin's score loses this per squared metre from the motion prior, so that along a corridor "
       "the prior's pose wins [1/m^2]")
      ("map-resolution", po::value<double>()->default_value(0.05), "occupancy grid cell [m]")
      ("reference-map", po::bool_switch(),
       "slam: also draw reference_map.{pgm,yaml,png,svg} from the log's reference poses (a keyframe log's "
       "GMapping-corrected poses), with the same grid writer")
      ("quiet", po::bool_switch(), "no summary on stdout");
  addScanTimingOption(cl);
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

slam::ScanMatcherConfig matcherConfig(const CommandLine& cl) {
  evaluation::MatcherConfig m;
  applyMatcherOptions(cl, m);
  slam::ScanMatcherConfig config;
  config.psm = m.psm;
  config.sensor = m.psm_sensor;
  const std::string matcher = cl.get<std::string>("matcher");
  requireChoice(matcher, {"psm", "psm+moved", "psm+linear+moved"}, "--matcher");
  config.robust = matcher != "psm";
  if (matcher == "psm+linear+moved") config.robust_config.handling = MovedTargetHandling::kRestore;
  return config;
}

slam::SlamConfig slamConfig(const CommandLine& cl, bool closures) {
  slam::SlamConfig config;
  config.loop_closures = closures;
  config.odometry.matcher = matcherConfig(cl);
  config.loop_closure.matcher = config.odometry.matcher;
  config.odometry.keyframe_distance = cl.get<double>("keyframe-distance");
  config.odometry.keyframe_angle = cl.get<double>("keyframe-angle") * kDegToRad;
  const std::vector<std::string> noise = splitList(cl.get<std::string>("odometry-noise"));
  try {
    if (noise.size() != 4) throw std::invalid_argument("four values");
    config.odometry.odometry_sigma_translation = std::stod(noise[0]);
    config.odometry.odometry_sigma_per_metre = std::stod(noise[1]);
    config.odometry.odometry_sigma_rotation = std::stod(noise[2]) * kDegToRad;
    config.odometry.odometry_sigma_per_radian = std::stod(noise[3]);
  } catch (const std::exception&) {
    throw UsageError("--odometry-noise '" + cl.get<std::string>("odometry-noise") + "': expected T,TM,R,RR");
  }
  config.odometry.fuse_odometry = !cl.get<bool>("no-odometry-fusion");
  config.odometry.match_outlier_gate = cl.get<double>("match-outlier-gate");
  config.odometry.refinement_keyframes = cl.get<std::size_t>("refine-keyframes");
  config.odometry.wide_basin.enabled = !cl.get<bool>("no-wide-basin");
  config.odometry.wide_basin.vote_margin = cl.get<double>("wide-basin-vote");
  config.odometry.wide_basin.matcher.translation_penalty = cl.get<double>("wide-basin-penalty");
  config.odometry.timing = scanTimingOption(cl);
  if (closures) {
    config.loop_closure.search_radius = cl.get<double>("search-radius");
    config.loop_closure.max_search_radius = std::max(config.loop_closure.max_search_radius, config.loop_closure.search_radius);
    config.loop_closure.max_candidates = cl.get<std::size_t>("max-candidates");
    config.loop_closure.guess_search_sigma = cl.get<double>("closure-search-sigma");
  }
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return config;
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

/** \brief NAME.pgm + NAME.yaml, NAME.png, NAME.svg of `scans` at `poses`: occupied cells, the trajectory `path`
  * and the closures (pairs of positions). */
void writeMaps(const std::string& dir, const std::string& name, const CommandLine& cl,
               const std::vector<PolarScan>& scans, const std::vector<slam::Pose2>& poses,
               const std::vector<slam::Pose2>& path,
               const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& closures) {
  slam::OccupancyGridConfig grid_config;
  grid_config.resolution = cl.get<double>("map-resolution");
  slam::OccupancyGrid grid(grid_config);
  grid.build(scans, poses);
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
void writeMaps(const std::string& dir, const CommandLine& cl, const slam::Slam& slam, const slam::ScanLog& log) {
  std::vector<PolarScan> scans;
  std::vector<slam::Pose2> poses;
  for (const slam::Keyframe& k : slam.keyframes()) {
    scans.push_back(k.scan);
    poses.push_back(k.pose);
  }
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> closures;
  for (const slam::LoopClosure& c : slam.closures())
    closures.emplace_back(poses[c.constraint.from].head<2>(), poses[c.constraint.to].head<2>());
  writeMaps(dir, "map", cl, scans, poses, slam.trajectory(), closures);
  if (!cl.get<bool>("reference-map")) return;
  scans.clear();
  poses.clear();
  for (const slam::LoggedScan& s : log.scans) {  // run() checked that every scan has one
    scans.push_back(s.frame.scan);
    poses.push_back(*s.reference);
  }
  writeMaps(dir, "reference_map", cl, scans, poses, poses, {});
}

void printSummary(const slam::ScanLog& log, const slam::Slam& slam, double total_seconds, const std::string& dir,
                  bool closures) {
  const slam::SlamTiming& t = slam.timing();
  std::printf("input        %s\nscans        %zu\nkeyframes    %zu\nfailed       %zu matches (the prior stands)\n"
              "outvoted     %zu matches by the odometry and constant velocity (the odometry stands)\n"
              "fused        %zu matches with the log's odometry\nrefined      %zu matches against the local map\n"
              "wide basin   %zu scans started from the correlative search\n",
              log.source.c_str(), log.scans.size(), slam.keyframes().size(), slam.odometry().failedMatches(),
              slam.odometry().outvotedMatches(), slam.odometry().fusedMatches(), slam.odometry().refinedMatches(),
              slam.odometry().wideBasinMoves());
  const slam::NoiseScale &o = slam.odometry().odometryNoise(), &c = slam.odometry().constantVelocityNoise();
  std::printf("noise scale  odometry x%.2f translation, x%.2f rotation (%zu samples); constant velocity x%.2f, "
              "x%.2f (%zu samples)\n",
              o.translation(), o.rotation(), o.samples(), c.translation(), c.rotation(), c.samples());
  if (log.saturation) std::printf("saturation   %s\n", io::describe(*log.saturation).c_str());
  if (closures) {
    const slam::LoopClosureStats& s = slam.closureStats();
    std::printf("closures     %zu accepted of %zu candidates, %zu searched by branch and bound (rejected: %zu score, "
                "%zu not converged, %zu residual, %zu overlap, %zu covariance, %zu inconsistent; %zu matches; "
                "%zu refined)\n",
                s.accepted, s.candidates, s.searches, s.score, s.not_converged, s.residual, s.overlap, s.covariance,
                s.inconsistent, s.matches, s.refined);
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
  addInputOptions(cl);
  if (closures)
    cl.options()
        ("search-radius", po::value<double>()->default_value(2.0), "loop candidates within this distance (+3 sigma) [m]")
        ("closure-search-sigma", po::value<double>()->default_value(0.25),
         "above this uncertainty of a loop candidate [m], search it by branch and bound over its submap "
         "(a window of at least +-7 m / +-30 deg) before PSM verifies; inf: PSM from the graph's guess only")
        ("max-candidates", po::value<std::size_t>()->default_value(5), "loop candidates verified per keyframe");
  if (!cl.parse(args)) return kExitOk;
  slam::SlamConfig config = slamConfig(cl, closures);
  const std::string dir = outputDirectory(cl);
  const slam::ScanLog log = readInput(cl);
  if (closures && cl.get<bool>("reference-map"))
    for (std::size_t i = 0; i < log.scans.size(); ++i)
      if (!log.scans[i].reference)
        throw UsageError("--reference-map: scan " + std::to_string(i) + " of " + log.source +
                         " has no reference pose (only keyframe logs have them)");
  std::vector<double> times;
  for (const auto& s : log.scans) times.push_back(s.frame.timestamp);
  const slam::TimestampCheck clock = slam::checkTimestamps(times);
  if (!clock.usable()) {
    config.odometry.use_timestamps = false;
    std::fprintf(stderr,
                 "polarscan %s: %s: %s; scan order is used instead (constant velocity per scan, no deskewing; "
                 "trajectory.tsv keys each pose by its scan index, trajectory.tum is timed by it)\n",
                 name, log.source.c_str(), clock.describe().c_str());
  }

  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const auto start = std::chrono::steady_clock::now();
  slam::Slam slam(config);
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
  if (closures) writeMaps(dir, cl, slam, log);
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
