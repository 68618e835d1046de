// polarscan.Slam, odometry and slam_log: `polarscan slam` and `polarscan odometry` from Python. The keywords are
// the commands' flags through the one mapping both use (parameters/slam_options.h and the parameter table).
#include "slam.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <polarscan/parameters/slam_options.h>
#include <polarscan/slam/logged_scans.h>
#include <polarscan/slam/occupancy_grid.h>
#include <polarscan/slam/slam.h>

#include "keyword_parameters.h"
#include "scan.h"

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

const std::vector<std::string> kMatcherSections{"psm", "restoration", "robust"};

/** The settings of `polarscan slam` (closures) or `polarscan odometry` from keywords named as their flags.
  * A bad name or value raises ValueError (pybind11 translates ParameterError and the range checks'
  * std::invalid_argument) with the CLI's message, "keyword NAME" in place of the flag. */
parameters::SlamSettings settingsFromKeywords(const py::kwargs& keywords, bool closures) {
  std::vector<Keyword> known = tableKeywords(kMatcherSections);
  for (const parameters::SlamOption* o : parameters::slamOptions(closures)) known.push_back({"slam", o->name});
  std::vector<parameters::Assignment> matcher;
  std::vector<parameters::Assignment> options;
  for (auto& a : keywordAssignments(keywords, known)) (a.section == "slam" ? options : matcher).push_back(std::move(a));
  evaluation::MatcherConfig config;
  parameters::applyAssignments(matcher, config);
  return parameters::slamSettings(config, options, closures);
}

/** The "Keyword parameters" of a docstring: the command's options, then the matcher's. */
std::string slamParameterDocs(bool closures) {
  std::string doc = "Options of `polarscan " + std::string(closures ? "slam" : "odometry") +
                    "` (the flags' names in snake_case; values as on the command line, lists also as tuples):\n";
  for (const parameters::SlamOption* o : parameters::slamOptions(closures)) doc += "  " + o->name + ": " + o->describe() + "\n";
  return doc + "\n" + parameterDocs(kMatcherSections);
}

/** "search_radius, closure_search_sigma, max_candidates": the options of `slam` that `odometry` lacks. */
std::string closureOnlyOptions() {
  const std::vector<const parameters::SlamOption*> odometry = parameters::slamOptions(false);
  std::string names;
  for (const parameters::SlamOption* o : parameters::slamOptions(true))
    if (std::find(odometry.begin(), odometry.end(), o) == odometry.end()) names += (names.empty() ? "" : ", ") + o->name;
  return names;
}

/** (N, 4) float64 rows t [s], x [m], y [m], theta [rad]. */
py::array_t<double> timedPoses(const std::vector<double>& times, const std::vector<slam::Pose2>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t(4)});
  auto r = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    const auto k = static_cast<std::size_t>(i);
    r(i, 0) = times[k];
    for (py::ssize_t j = 0; j < 3; ++j) r(i, j + 1) = poses[k][j];
  }
  return out;
}

/** A SLAM run: its settings and the C++ Slam fed scan by scan (polarscan.Slam; odometry() and slam_log() return
  * one, finished). */
class SlamRun {
 public:
  explicit SlamRun(const parameters::SlamSettings& settings) : settings_(settings), slam_(settings_.slam) {}

  void add(const Scan& scan, const py::object& odometry, std::optional<double> stamp) {
    slam::ScanFrame frame;
    frame.scan = polarScanOf(scan);
    if (!odometry.is_none()) frame.odometry = poseArgument(odometry, "odometry");
    const auto& scans = slam_.odometry().scans();
    const double previous = scans.empty() ? -std::numeric_limits<double>::infinity() : scans.back().timestamp;
    if (!stamp) {
      if (!settings_.slam.odometry.timing.instantaneous())
        throw py::value_error("stamp: needed with scan_timing (the returns are deskewed with the velocity between "
                              "the stamps)");
      frame.timestamp = scans.empty() ? 0.0 : previous + 1.0;
    } else {
      frame.timestamp = *stamp;
      if (!std::isfinite(frame.timestamp) || frame.timestamp < previous)
        throw py::value_error("stamp: " + parameters::formatDouble(frame.timestamp) +
                              " [s] must be finite and not before the previous scan's (" +
                              parameters::formatDouble(previous) + " s)");
    }
    if (scans.empty() && frame.odometry) slam_.setOrigin(*frame.odometry);
    py::gil_scoped_release release;
    slam_.add(frame);
  }

  /** All scans of a log from the log's first pose, then finish(): what `polarscan slam LOG` runs (the settings
    * fitted to the log: see runLog()). With reference_map, also the map of the log's reference poses. */
  void run(const slam::ScanLog& log) {
    slam_.setOrigin(log.origin);
    for (const slam::LoggedScan& s : log.scans) slam_.add(s.frame);
    slam_.finish();
    if (settings_.reference_map) reference_map_ = slam::referenceMap(log, settings_.map);
  }

  void finish() {
    py::gil_scoped_release release;
    slam_.finish();
  }

  py::array_t<double> trajectory() const {
    std::vector<double> times;
    for (const slam::TrackedScan& s : slam_.odometry().scans()) times.push_back(s.timestamp);
    return timedPoses(times, slam_.trajectory());
  }

  py::array_t<double> keyframes() const {
    std::vector<double> times;
    std::vector<slam::Pose2> poses;
    for (const slam::Keyframe& k : slam_.keyframes()) {
      times.push_back(k.timestamp);
      poses.push_back(k.pose);
    }
    return timedPoses(times, poses);
  }

  slam::OccupancyGrid map() const {
    py::gil_scoped_release release;
    return slam::keyframeMap(slam_, settings_.map);
  }

  /** The reference_map=True grid of slam_log() or odometry(). */
  const slam::OccupancyGrid& referenceMap() const {
    if (!reference_map_)
      throw py::value_error("reference_map(): give reference_map=True to slam_log() or odometry() on a keyframe log "
                            "(keyframes=True: its GMapping-corrected poses)");
    return *reference_map_;
  }

  py::dict stats() const {
    const slam::KeyframeOdometry& o = slam_.odometry();
    const slam::LoopClosureStats& c = slam_.closureStats();
    const slam::SlamTiming& t = slam_.timing();
    py::dict d;
    d["scans"] = o.scans().size();
    d["keyframes"] = o.keyframes().size();
    d["failed"] = o.failedMatches();
    d["outvoted"] = o.outvotedMatches();
    d["disputed"] = o.disputedMatches();
    d["fused"] = o.fusedMatches();
    d["refined"] = o.refinedMatches();
    d["wide_basin"] = o.wideBasinMoves();
    d["placed_on_map"] = o.placedOnMap();  // PSM failed from every prior; the map placed the scan
    // The online scales of the two priors' noise models (translation, rotation).
    d["odometry_noise_scale"] = py::make_tuple(o.odometryNoise().translation(), o.odometryNoise().rotation());
    d["constant_velocity_noise_scale"] =
        py::make_tuple(o.constantVelocityNoise().translation(), o.constantVelocityNoise().rotation());
    d["closure_candidates"] = c.candidates;
    d["closures_accepted"] = c.accepted;
    d["closure_searches"] = c.searches;
    d["optimizations"] = slam_.optimizations();
    d["matching_s"] = t.matching;
    d["loop_search_s"] = t.loop_search;
    d["optimization_s"] = t.optimization;
    return d;
  }

  const slam::Slam& slam() const { return slam_; }

 private:
  parameters::SlamSettings settings_;
  slam::Slam slam_;
  std::optional<slam::OccupancyGrid> reference_map_;
};

/** odometry() and slam_log(): the scans of a CARMEN log, a Radish keyframe log or a bag through a new run, fitted
  * to the log as `polarscan odometry` / `slam` fit it: reference_map needs a reference pose on every scan, and
  * where the log's timestamps repeat or go back, the run tracks in scan order (a RuntimeWarning says so, where
  * the CLI says it on stderr). */
std::unique_ptr<SlamRun> runLog(const std::string& path, const py::object& topic, bool keyframes,
                                const py::kwargs& keywords, bool closures) {
  parameters::SlamSettings settings = settingsFromKeywords(keywords, closures);
  if (!topic.is_none() && keyframes) throw py::value_error("give topic (a ROS bag) or keyframes=True (a Radish log), not both");
  const bool bag = !topic.is_none();
  if (!bag && path.size() > 4 && path.compare(path.size() - 4, 4, ".bag") == 0)
    throw py::value_error("topic: " + path + " is a ROS bag: give the sensor_msgs/LaserScan topic, e.g. topic='/scan'");
  const std::string bag_topic = bag ? topic.cast<std::string>() : std::string();
  slam::ScanLog log;
  {
    py::gil_scoped_release release;
    log = bag ? slam::readBagScans(path, bag_topic) : keyframes ? slam::readKeyframeScans(path) : slam::readCarmenScans(path);
  }
  if (settings.reference_map) {
    try {
      slam::requireReferencePoses(log);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("keyword reference_map: ") + e.what());
    }
  }
  const slam::TimestampCheck clock = slam::checkTimestamps(log);
  if (!clock.usable()) {
    settings.slam.odometry.use_timestamps = false;
    const std::string message = log.source + ": " + clock.describe() +
                                "; scan order is used instead (constant velocity per scan, no deskewing)";
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  }
  auto run = std::make_unique<SlamRun>(settings);
  py::gil_scoped_release release;
  run->run(log);
  return run;
}

}  // namespace

void bindSlam(py::module_& m) {
  py::class_<slam::LoopClosure>(m, "LoopClosure",
                                "An accepted loop closure: keyframe to_keyframe seen from the earlier from_keyframe "
                                "(rows of Slam.keyframes), verified by PSM.")
      .def_property_readonly("from_keyframe", [](const slam::LoopClosure& c) { return c.constraint.from; })
      .def_property_readonly("to_keyframe", [](const slam::LoopClosure& c) { return c.constraint.to; })
      .def_property_readonly("pose", [](const slam::LoopClosure& c) { return c.constraint.relative; },
                             "(x [m], y [m], theta [rad]) of to_keyframe in the frame of from_keyframe")
      .def_property_readonly("covariance", [](const slam::LoopClosure& c) { return c.constraint.covariance; },
                             "3x3 covariance of the pose [m^2, rad^2]")
      .def_readonly("mean_residual", &slam::LoopClosure::mean_residual, "mean range residual of the match [m]")
      .def_readonly("mahalanobis", &slam::LoopClosure::mahalanobis,
                    "squared Mahalanobis distance of the match from its guess [chi^2, 3 dof]")
      .def("__repr__", [](const slam::LoopClosure& c) {
        return "<polarscan.LoopClosure keyframe " + std::to_string(c.constraint.to) + " seen from keyframe " +
               std::to_string(c.constraint.from) + ">";
      });

  py::class_<slam::OccupancyGrid>(
      m, "OccupancyGrid",
      "The occupancy grid of a run (log-odds, ray cast from the keyframes at their poses): the map `polarscan\n"
      "slam` writes. Cell (x, y) is row y, column x of the arrays (row 0 is the lowest y, as in ROS' OccupancyGrid)\n"
      "and covers origin + resolution * [x, x + 1) x [y, y + 1) in the world frame; `image` alone is top row first.\n"
      "Plot: imshow(grid.probability, origin='lower', extent=grid.extent) or imshow(grid.image, extent=grid.extent).")
      .def_property_readonly("resolution", &slam::OccupancyGrid::resolution, "cell size [m]")
      .def_property_readonly("origin", [](const slam::OccupancyGrid& g) { return py::make_tuple(g.origin().x(), g.origin().y()); },
                             "(x, y) [m] of the lower left corner of cell (0, 0) in the world frame")
      .def_property_readonly("shape", [](const slam::OccupancyGrid& g) { return py::make_tuple(g.height(), g.width()); },
                             "(rows, columns) = (cells along y, cells along x)")
      .def_property_readonly("extent", [](const slam::OccupancyGrid& g) {
        const double x = g.origin().x();
        const double y = g.origin().y();
        return py::make_tuple(x, x + g.width() * g.resolution(), y, y + g.height() * g.resolution());
      }, "(left, right, bottom, top) [m], matplotlib's imshow extent")
      .def_property_readonly("probability", [](const slam::OccupancyGrid& g) {
        py::array_t<double> out({g.height(), g.width()});
        auto r = out.mutable_unchecked<2>();
        for (int y = 0; y < g.height(); ++y)
          for (int x = 0; x < g.width(); ++x)
            r(y, x) = g.observed(x, y) ? g.probability(x, y) : std::numeric_limits<double>::quiet_NaN();
        return out;
      }, "(rows, columns) float64 occupancy probability of each cell; NaN where no beam passed (unknown)")
      .def_property_readonly("log_odds", [](const slam::OccupancyGrid& g) {
        py::array_t<float> out({g.height(), g.width()});
        auto r = out.mutable_unchecked<2>();
        for (int y = 0; y < g.height(); ++y)
          for (int x = 0; x < g.width(); ++x) r(y, x) = g.logOdds(x, y);
        return out;
      }, "(rows, columns) float32 log-odds of each cell; 0 = unknown")
      .def_property_readonly("image", [](const slam::OccupancyGrid& g) {
        const std::vector<std::uint8_t> pixels = g.image();
        return py::array_t<std::uint8_t>({g.height(), g.width()}, pixels.data());
      }, "(rows, columns) uint8, TOP row first: the pixels of map.pgm (0 occupied, 254 free, 205 unknown)")
      .def("__repr__", [](const slam::OccupancyGrid& g) {
        return "<polarscan.OccupancyGrid " + std::to_string(g.width()) + " x " + std::to_string(g.height()) + " cells of " +
               parameters::formatDouble(g.resolution()) + " m>";
      });

  py::class_<SlamRun>(
      m, "Slam",
      ("SLAM as `polarscan slam`: keyframe odometry (PSM, or the robust pipeline, each match refined against a\n"
       "local map), loop closures verified by PSM, a Ceres pose graph (docs/slam.md).\n\n"
       "  s = polarscan.Slam(scan_timing=(6.67, 13.33))\n"
       "  for m in polarscan.read_carmen(log):\n"
       "      if m.type in ('FLASER', 'ROBOTLASER1'): s.add(m.scan, odometry=m.odom, stamp=m.timestamp)\n"
       "  s.finish(); s.trajectory, s.map(), s.closures\n\n"
       "Slam(loop_closures=False, **params) is the keyframe odometry of `polarscan odometry` alone. One Slam per\n"
       "thread: add() and finish() release the GIL.\n\n" +
       slamParameterDocs(true) + "\nloop_closures=False takes the options of `polarscan odometry`: no " +
       closureOnlyOptions() + ".").c_str())
      .def(py::init([](bool loop_closures, const py::kwargs& keywords) {
        const parameters::SlamSettings settings = settingsFromKeywords(keywords, loop_closures);
        if (settings.reference_map)
          throw py::value_error("keyword reference_map: only slam_log() and odometry() draw it (from a keyframe "
                                "log's reference poses)");
        return new SlamRun(settings);
      }), py::kw_only(), py::arg("loop_closures") = true)
      .def("add", &SlamRun::add, py::arg("scan"), py::arg("odometry") = py::none(), py::arg("stamp") = py::none(),
           "Tracks one Scan; on a new keyframe, searches loop closures. odometry: the robot's (x [m], y [m],\n"
           "theta [rad]) from its wheels, in any fixed frame (the motion prior, fused with the match); None: constant\n"
           "velocity. stamp: acquisition time [s], non-decreasing; None: 1 s after the previous scan (0 for the\n"
           "first), not with scan_timing. The first scan sits at its odometry pose (as `polarscan slam` places a\n"
           "log's first scan), or at the origin.")
      .def("finish", &SlamRun::finish, "The final optimisation (when closures came in since the last one).")
      .def_property_readonly("trajectory", &SlamRun::trajectory,
                             "(N, 4) float64: t [s], x [m], y [m], theta [rad] of every scan added, from the optimised "
                             "keyframes (trajectory.tsv of the CLI)")
      .def_property_readonly("keyframes", &SlamRun::keyframes, "(K, 4) float64: t, x, y, theta of the keyframes")
      .def_property_readonly("closures", [](const SlamRun& r) { return r.slam().closures(); },
                             "the accepted LoopClosures")
      .def("map", &SlamRun::map, "The OccupancyGrid of the keyframes at their current poses, of map_resolution.")
      .def("reference_map", &SlamRun::referenceMap, py::return_value_policy::copy,
           "The OccupancyGrid of every scan at the log's reference pose (GMapping's corrected poses of a keyframe\n"
           "log), as map() draws the keyframes: `polarscan slam --reference-map`'s reference_map.*. Only after\n"
           "slam_log() or odometry() with reference_map=True.")
      .def_property_readonly("stats", &SlamRun::stats,
                             "what the CLI's summary prints: scans, keyframes, failed, outvoted, fused and refined "
                             "matches, wide_basin (scans started from the correlative search), closure_candidates, "
                             "closures_accepted, closure_searches (by branch and bound), optimizations, and seconds "
                             "spent (matching_s, loop_search_s, optimization_s)")
      .def("__repr__", [](const SlamRun& r) {
        return "<polarscan.Slam " + std::to_string(r.slam().odometry().scans().size()) + " scans, " +
               std::to_string(r.slam().keyframes().size()) + " keyframes, " +
               std::to_string(r.slam().closures().size()) + " closures>";
      });

  const std::string inputs =
      "path: a CARMEN log (FLASER, ROBOTLASER1; plain or .gz), a ROS 1 bag with topic='/scan' (no odometry:\n"
      "constant velocity), or with keyframes=True a GMapping-corrected Radish log (its keyframes, the raw odometry\n"
      "as prior). Returns the finished Slam. Raises FormatError naming the file and line of what it cannot read.\n\n";
  m.def("slam_log", [](const std::string& path, const py::object& topic, bool keyframes, const py::kwargs& kw) {
    return runLog(path, topic, keyframes, kw, true);
  }, py::arg("path"), py::arg("topic") = py::none(), py::arg("keyframes") = false,
        ("slam_log(path, topic=None, keyframes=False, **params) -> Slam: `polarscan slam` on a log or bag: the\n"
         "trajectory and map the CLI writes.\n" + inputs + slamParameterDocs(true)).c_str());
  m.def("odometry", [](const std::string& path, const py::object& topic, bool keyframes, const py::kwargs& kw) {
    return runLog(path, topic, keyframes, kw, false);
  }, py::arg("path"), py::arg("topic") = py::none(), py::arg("keyframes") = false,
        ("odometry(path, topic=None, keyframes=False, **params) -> Slam: `polarscan odometry` on a log or bag\n"
         "(keyframe odometry, no loop closures): the trajectory the CLI writes.\n" + inputs +
         slamParameterDocs(false)).c_str());
}

}  // namespace python
}  // namespace polarscan
