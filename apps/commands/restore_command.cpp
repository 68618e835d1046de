// `polarscan restore`: scan restoration (Lee, Lee & Lee 2013, Section 3) of one scan, with an SVG figure (issue 3).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <polarscan/common/planar_pose.h>

#include <polarscan/filters/scan_restoration.h>
#include <polarscan/io/scan_pcd.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/robust_scan_matching.h>

#include "cli_options.h"
#include "command_registry.h"
#include "matcher_options.h"
#include "scan_files.h"
#include "svg_writer.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Eigen::Vector2d xy(const pcl::PointXYZ& p) { return {p.x, p.y}; }

/** \brief The filter with `parameters` on `geometry`. \throws UsageError naming a parameter out of range. */
ScanRestoration<pcl::PointXYZ> restorationFilter(const RestorationParameters& parameters, const ScanGeometry& geometry) {
  ScanRestoration<pcl::PointXYZ> filter;
  filter.setParameters(parameters);
  filter.setScanGeometry(geometry);
  try {
    filter.getParameters().validate(geometry.angle_increment);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return filter;
}

void printReport(const RestorationDiagnostics& d, const ScanGeometry& geometry) {
  std::size_t returns = 0, breakpoints = 0, restored = 0;
  for (const auto& s : d.segmentation.segments) returns += s.size();
  for (const auto b : d.segmentation.breakpoint) breakpoints += b;
  for (const auto r : d.restored) restored += r;
  std::printf("beams %zu, returns %zu, segments %zu, breakpoints %zu, restored points %zu\n", geometry.beam_count,
              returns, d.segmentation.segments.size(), breakpoints, restored);
  if (!d.note.empty()) std::printf("note: %s\n", d.note.c_str());
  std::printf("targets %zu\n", d.targets.size());
  if (!d.targets.empty()) std::printf("  %-6s %-6s %-7s %s\n", "first", "last", "points", "reason");
  for (const auto& t : d.targets)
    std::printf("  %-6zu %-6zu %-7zu %s\n", t.first, t.last, t.last - t.first + 1, toString(t.reason));
  std::printf("runs %zu\n", d.runs.size());
  if (!d.runs.empty()) std::printf("  %-6s %-6s %-19s %-12s %s\n", "first", "last", "outcome", "used", "closure_m");
  for (const auto& r : d.runs) {
    const bool done = r.outcome == RunOutcome::kRestored;
    std::printf("  %-6zu %-6zu %-19s %-12s %s\n", r.first, r.last, toString(r.outcome),
                done ? toString(r.restoration.used) : "-",
                done ? std::to_string(r.restoration.closure_error).c_str() : "-");
  }
}

/** Colour of the returns another scan saw through (--targets moved). */
const char* const kMovedColour = "#c000c0";

/** \brief The figure of the paper's Figures 3 and 13: points coloured by segment, breakpoints (x),
  * targets (rings), moved returns (magenta, with --targets moved), restored points (red, joined to their
  * anchors), the sensor, a 0.5 m grid. */
void drawFigure(const std::string& path, const std::string& title, const Cloud& input, const Cloud& output,
                const RestorationDiagnostics& d, const MovedReturns* moved) {
  std::vector<Eigen::Vector2d> all;
  for (const auto& p : input) all.push_back(xy(p));
  for (const auto& p : output) all.push_back(xy(p));
  double extent = 1.0;
  for (const auto& p : all)
    if (p.allFinite()) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  SvgCanvas svg = SvgCanvas::fitting(all, 0.5, std::min(100.0, 1200.0 / (2.0 * extent)));
  svg.grid(0.5);
  svg.sensor({0.0, 0.0}, 0.0, "#000000");
  const std::string restored_colour = kHighlightColour;
  const auto& seg = d.segmentation;
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (i < seg.segment_index.size() && seg.segment_index[i] >= 0)
      svg.dot(xy(input[i]), 2.2, categoryColour(static_cast<std::size_t>(seg.segment_index[i])));
    if (i < seg.breakpoint.size() && seg.breakpoint[i]) svg.cross(xy(input[i]), 3.5, "#000000", 1.0);
    if (moved && i < moved->evidence.size() && moved->evidence[i] == ReturnEvidence::kMoved)
      svg.dot(xy(input[i]), 3.2, kMovedColour);
  }
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    const auto& target = d.targets[t];
    for (std::size_t i = target.first; i <= target.last && i < input.size(); ++i) svg.ring(xy(input[i]), 4.5, "#555555");
    const std::size_t mid = (target.first + target.last) / 2;
    if (mid < input.size())
      svg.text(xy(input[mid]), "T" + std::to_string(t + 1) + " " + std::to_string(target.first) + "-" +
                                   std::to_string(target.last) + " (" + toString(target.reason) + ")",
               10.0, "#333333", 6.0, -6.0);
  }
  for (const auto& run : d.runs) {
    if (run.outcome != RunOutcome::kRestored) continue;
    std::vector<Eigen::Vector2d> chain;
    for (std::size_t i = run.first == 0 ? 0 : run.first - 1; i <= run.last + 1 && i < output.size(); ++i)
      chain.push_back(xy(output[i]));
    svg.polyline(chain, restored_colour, 1.0);
  }
  for (std::size_t i = 0; i < output.size() && i < d.restored.size(); ++i)
    if (d.restored[i]) svg.dot(xy(output[i]), 2.6, restored_colour);
  svg.caption(10, 16, title, 13.0);
  svg.caption(10, 32,
              std::string("dots: segments (colours)   x: breakpoints   o: targets   ") +
                  (moved ? "magenta: moved (seen through by the other scan)   " : "") + "red: restored   grid 0.5 m",
              11.0, "#444");
  svg.save(path);
}

int runRestore(const std::vector<std::string>& args) {
  CommandLine cl("restore", "IN.pcd OUT.pcd [--interpolation linear|nearest|polynomial|cartesian] "
                            "[--segmentation abd|distance] [--targets paper|moved --other OTHER.pcd] [--svg FIG.svg] [--config FILE] [--PARAMETER VALUE]",
                 "Restores the parts of a scan hidden by moving obstacles (Lee, Lee & Lee 2013): segments the scan,\n"
                 "computes its curvature function, picks restoration targets (small segments, Eq. 13, and runs\n"
                 "between curvature-gradient peaks, Eq. 14) and interpolates them. Writes the restored scan (same\n"
                 "beams, NaN kept for no return) and prints the segments, targets (beam index ranges and reason)\n"
                 "and restored runs. With --targets moved the targets are the returns that OTHER, another scan of\n"
                 "the same place, saw through after matching it against IN (robust/moved_returns.h); runs that\n"
                 "cannot be restored are removed (NaN), as in the robust matcher.");
  cl.positional("IN.pcd", "scan to restore (PCD, one point per beam, NaN for no return)")
      .positional("OUT.pcd", "restored scan to write");
  cl.options()
      ("svg", po::value<std::string>(), "also draw the scan, its segments, breakpoints, targets and restored points")
      ("binary", po::bool_switch(), "write OUT.pcd as binary PCD (default ASCII)")
      ("targets", po::value<std::string>()->default_value("paper"),
       "paper (Eqs. 13-14, this scan alone) | moved (what --other saw through, after matching it)")
      ("other", po::value<std::string>(), "with --targets moved: another scan of the same place (PCD)")
      ("guess", po::value<std::string>()->default_value("0,0,0"),
       "with --targets moved: pose of OTHER's sensor in IN's frame to match from, x,y,theta [m,m,rad]");
  addMatcherOptions(cl);
  if (!cl.parse(args)) return kExitOk;
  evaluation::MatcherConfig config;
  applyMatcherOptions(cl, config);

  const std::string in_path = cl.get<std::string>("IN.pcd");
  const std::string out_path = cl.get<std::string>("OUT.pcd");
  const std::string targets = cl.get<std::string>("targets");
  requireChoice(targets, {"paper", "moved"}, "--targets");
  if (targets == "moved" && !cl.has("other")) throw UsageError("--targets moved needs --other OTHER.pcd");
  if (targets == "paper" && cl.has("other")) throw UsageError("--other is used only with --targets moved");
  const ScanFile in = loadScanFile(in_path, "IN.pcd");
  ScanRestoration<pcl::PointXYZ> filter = restorationFilter(config.restoration, in.geometry);
  Cloud::Ptr input(new Cloud(in.cloud));
  Cloud output;
  RobustScanMatching<pcl::PointXYZ, pcl::PointXYZ> robust;
  const RestorationDiagnostics* diagnostics = &filter.getDiagnostics();
  const MovedReturns* moved = nullptr;
  if (targets == "moved") {
    const ScanFile other = loadScanFile(cl.get<std::string>("other"), "--other");
    const auto guess = parsePose(cl.get<std::string>("guess"), "--guess");
    RobustMatchingConfig robust_config = config.robust;
    robust_config.handling = MovedTargetHandling::kRestore;
    robust_config.restoration = filter.getParameters();
    robust.setConfig(robust_config);
    auto psm = std::make_shared<PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>>();
    psm->setConfig(config.psm);
    if (config.psm_sensor) psm->setSensorPreset(*config.psm_sensor);
    robust.setMatcher(psm);
    robust.setTargetScanGeometry(in.geometry);
    robust.setSourceScanGeometry(other.geometry);
    robust.setInputTarget(input);
    robust.setInputSource(Cloud::Ptr(new Cloud(other.cloud)));
    Cloud aligned;
    robust.align(aligned, planarTransform(Eigen::Vector3d(guess[0], guess[1], guess[2])));
    if (!robust.hasConverged())
      std::printf("note: matching %s against %s did not converge (%s); targets from its last estimate\n",
                  cl.get<std::string>("other").c_str(), in_path.c_str(), robust.getFailureMessage().c_str());
    output = robust.getRematchCount() > 0 ? robust.getCleanedTarget() : in.cloud;
    moved = &robust.getTargetMovedReturns();
    diagnostics = &robust.getTargetRestoration();
    const Eigen::Vector3d pose = planarPose(robust.getFinalTransformation());
    std::printf("other %s at x %.4f m, y %.4f m, theta %.4f rad; moved returns %zu\n",
                cl.get<std::string>("other").c_str(), pose.x(), pose.y(), pose.z(), moved->moved_count);
  } else {
    filter.setInputCloud(input);
    filter.filter(output);
    if (!filter.getFailureMessage().empty()) throw UsageError(in_path + ": " + filter.getFailureMessage());
  }
  io::saveScanPCD(out_path, output, in.geometry, cl.get<bool>("binary"));
  printReport(*diagnostics, in.geometry);
  if (cl.has("svg")) {
    drawFigure(cl.get<std::string>("svg"),
               in_path + ": " + toString(config.restoration.interpolation) + " interpolation, " +
                   toString(config.restoration.segmentation.method) + " segmentation, " + targets + " targets",
               in.cloud, output, *diagnostics, moved);
  }
  std::printf("wrote %s%s\n", out_path.c_str(), cl.has("svg") ? (" and " + cl.get<std::string>("svg")).c_str() : "");
  return kExitOk;
}

}  // namespace

POLARSCAN_COMMAND(restore, "restore the parts of a scan hidden by moving obstacles (Lee et al. 2013)", runRestore);

}  // namespace apps
}  // namespace polarscan
