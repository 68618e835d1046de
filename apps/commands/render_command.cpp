// `polarscan render`: SVG figures like Lee et al. (2013) Figures 13, 14 and 16 (raw scans, restored scans,
// matches without and with restoration) and error distributions per method from `eval --per-pair` (issue 4).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <polarscan/evaluation/method.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/evaluation/metrics.h>
#include <polarscan/filters/scan_restoration.h>
#include <polarscan/io/atomic_file.h>
#include <polarscan/io/format_error.h>

#include "cli_options.h"
#include "command_registry.h"
#include "scan_files.h"
#include "svg_writer.h"

namespace po = boost::program_options;

namespace polarscan {
namespace apps {
namespace {

using evaluation::ScanCloud;
using Points = std::vector<Eigen::Vector2d>;

const char* const kReferenceColour = "#1f5fbf";
const char* const kCurrentColour = "#d62728";
const char* const kRestoredColour = "#2ca02c";
const char* const kTruthColour = "#b0b0b0";

Points points(const ScanCloud& cloud, const Eigen::Vector3d& pose = Eigen::Vector3d::Zero()) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  Points out;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    out.emplace_back(pose.x() + c * p.x - s * p.y, pose.y() + s * p.x + c * p.y);
  }
  return out;
}

/** \brief Points of `restored` that differ from the input beam (the restored beams). */
Points restoredPoints(const ScanCloud& input, const ScanCloud& restored) {
  Points out;
  for (std::size_t i = 0; i < restored.size(); ++i) {
    const auto& r = restored.points[i];
    if (!std::isfinite(r.x)) continue;
    const bool changed = i >= input.size() || !std::isfinite(input.points[i].x) ||
                         std::hypot(r.x - input.points[i].x, r.y - input.points[i].y) > 1e-4;
    if (changed) out.emplace_back(r.x, r.y);
  }
  return out;
}

/** \brief Several canvases side by side in one SVG document (nested <svg> elements). */
std::string sideBySide(const std::vector<SvgCanvas>& panels) {
  double width = 0.0, height = 0.0;
  for (const auto& p : panels) {
    width += p.widthPx();
    height = std::max(height, p.heightPx());
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
      << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height << "\">\n";
  double x = 0.0;
  for (const auto& p : panels) {
    std::string doc = p.str();
    doc = doc.substr(doc.find("<svg"));
    doc.replace(0, 4, "<svg x=\"" + std::to_string(x) + "\" y=\"0\"");
    out << doc;
    x += p.widthPx();
  }
  out << "</svg>\n";
  return out.str();
}

void saveText(const std::string& path, const std::string& text) {
  io::AtomicFile out(path);
  out.stream() << text;
  try {
    out.commit();
  } catch (const io::FormatError&) {
    throw UsageError("cannot write '" + path + "'");
  }
}

std::string poseLabel(const std::string& name, const evaluation::MatchOutcome& o, const Eigen::Vector3d* truth) {
  char text[200];
  std::snprintf(text, sizeof text, "%s: x %.3f y %.3f th %.2f deg%s", name.c_str(), o.pose.x(), o.pose.y(),
                o.pose.z() * 180.0 / M_PI, o.converged ? "" : " (failed)");
  std::string label = text;
  if (truth) {
    const auto e = evaluation::poseError(o.pose, *truth);
    std::snprintf(text, sizeof text, ", error %.1f cm %.2f deg", 100.0 * e.translation, e.rotation * 180.0 / M_PI);
    label += text;
  }
  return label;
}

/** \brief Figures 13/14/16: raw, restored, matched without and with restoration. */
int renderScans(const CommandLine& cl) {
  const ScanFile ref = loadScanFile(cl.get<std::string>("REF"), "REF");
  const ScanFile cur = loadScanFile(cl.get<std::string>("CUR"), "CUR");
  evaluation::Method plain, restored;
  try {
    plain = evaluation::parseMethod(cl.get<std::string>("method"));
    if (plain.restore) throw UsageError("--method takes a matcher only; give the interpolation with --interpolation");
    restored = evaluation::parseMethod(cl.get<std::string>("method") + "+" + cl.get<std::string>("interpolation"));
  } catch (const evaluation::MethodError& e) {
    throw UsageError(std::string("--method/--interpolation: ") + e.what());
  }
  const auto g = parsePose(cl.get<std::string>("guess"), "--guess");
  const Eigen::Vector3d guess(g[0], g[1], g[2]);
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  const bool has_truth = cl.has("truth");
  if (has_truth) {
    const auto t = parsePose(cl.get<std::string>("truth"), "--truth");
    truth = Eigen::Vector3d(t[0], t[1], t[2]);
  }

  ScanRestoration<pcl::PointXYZ> restoration;
  restoration.setInterpolation(*restored.restore);
  ScanCloud ref_restored, cur_restored;
  restoration.setInputCloud(std::make_shared<ScanCloud>(ref.cloud));
  restoration.filter(ref_restored);
  restoration.setInputCloud(std::make_shared<ScanCloud>(cur.cloud));
  restoration.filter(cur_restored);

  const auto without = evaluation::MethodRunner(plain).match(ref.cloud, cur.cloud, guess);
  const auto with = evaluation::MethodRunner(restored).match(ref.cloud, cur.cloud, guess);

  Points extent = points(ref.cloud);
  for (const auto& pose : {Eigen::Vector3d::Zero().eval(), without.pose, with.pose}) {
    const Points moved = points(cur.cloud, pose);
    extent.insert(extent.end(), moved.begin(), moved.end());
  }
  const double grid = cl.get<double>("grid");
  const double scale = cl.get<double>("scale");
  auto panel = [&](const std::string& title) {
    SvgCanvas canvas = SvgCanvas::fitting(extent, 0.5, scale);
    canvas.grid(grid);
    canvas.caption(8, 16, title, 13);
    return canvas;
  };
  auto draw = [](SvgCanvas& canvas, const Points& pts, const std::string& colour, double radius) {
    for (const auto& p : pts) canvas.dot(p, radius, colour);
  };
  const double r = cl.get<double>("dot");
  const Eigen::Vector3d* truth_ptr = has_truth ? &truth : nullptr;

  std::vector<SvgCanvas> panels;
  panels.push_back(panel("raw scans R (blue) and C (red), each in its own sensor frame"));
  draw(panels.back(), points(ref.cloud), kReferenceColour, r);
  draw(panels.back(), points(cur.cloud), kCurrentColour, r);
  panels.back().sensor({0, 0}, 0, "#000");

  panels.push_back(panel("restored scans (" + cl.get<std::string>("interpolation") + "), restored beams green"));
  draw(panels.back(), points(ref_restored), kReferenceColour, r);
  draw(panels.back(), points(cur_restored), kCurrentColour, r);
  draw(panels.back(), restoredPoints(ref.cloud, ref_restored), kRestoredColour, r + 0.8);
  draw(panels.back(), restoredPoints(cur.cloud, cur_restored), kRestoredColour, r + 0.8);
  panels.back().sensor({0, 0}, 0, "#000");

  for (const auto* outcome : {&without, &with}) {
    const std::string name = evaluation::toString(outcome == &without ? plain : restored);
    panels.push_back(panel(poseLabel(name, *outcome, truth_ptr)));
    if (has_truth) draw(panels.back(), points(cur.cloud, truth), kTruthColour, r + 1.0);
    draw(panels.back(), points(ref.cloud), kReferenceColour, r);
    draw(panels.back(), points(cur.cloud, outcome->pose), kCurrentColour, r);
    panels.back().sensor({0, 0}, 0, kReferenceColour);
    panels.back().sensor(outcome->pose.head<2>(), outcome->pose.z(), kCurrentColour);
  }
  saveText(cl.get<std::string>("out"), sideBySide(panels));
  std::printf("wrote %s: raw, restored (%s), %s, %s%s\n", cl.get<std::string>("out").c_str(),
              cl.get<std::string>("interpolation").c_str(), poseLabel(evaluation::toString(plain), without, truth_ptr).c_str(),
              poseLabel(evaluation::toString(restored), with, truth_ptr).c_str(),
              has_truth ? " (grey: C at the true pose)" : "");
  return kExitOk;
}

/** \brief Per method: err_t [m] and err_theta [rad] of every pair in an `eval --per-pair` file. */
std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> readPerPair(const std::string& path,
                                                                                     std::vector<std::string>& order) {
  requireInputFile(path, "--per-pair");
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, '\t');) header.push_back(f);
  }
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw UsageError(path + ":1: missing column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_method = column("method"), c_t = column("err_t"), c_r = column("err_theta");
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> errors;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string v; std::getline(fields, v, '\t');) f.push_back(v);
    if (f.size() != header.size())
      throw UsageError(path + ":" + std::to_string(number) + ": expected " + std::to_string(header.size()) +
                       " fields, got " + std::to_string(f.size()));
    double t = 0.0, rot = 0.0;
    try {
      t = std::stod(f[c_t]);
      rot = std::stod(f[c_r]);
    } catch (const std::exception&) {
      throw UsageError(path + ":" + std::to_string(number) + ": err_t/err_theta is not a number");
    }
    if (!errors.count(f[c_method])) order.push_back(f[c_method]);
    errors[f[c_method]].first.push_back(t);
    errors[f[c_method]].second.push_back(rot);
  }
  if (order.empty()) throw UsageError(path + ": no rows");
  return errors;
}

/** \brief One cumulative distribution panel: fraction of pairs with error <= x, per method. */
SvgCanvas cdfPanel(const std::string& title, const std::string& unit, double max_error, const std::vector<std::string>& order,
                   const std::vector<std::vector<double>>& values) {
  const double width = 5.0, height = 4.0;  // plot box in canvas units (1 grid cell = a tick)
  const double legend = 2.0;               // room for the legend right of the plot
  SvgCanvas canvas({-0.9, -0.7}, {width + legend, height + 0.5}, 90.0);
  canvas.grid(1.0);
  canvas.caption(8, 16, title, 13);
  for (int k = 0; k <= 5; ++k) {
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", max_error * k / 5.0);
    canvas.text({k * width / 5.0, 0}, label, 10, "#000", -8, 14);
  }
  for (int k = 0; k <= 4; ++k) canvas.text({0, k * height / 4.0}, std::to_string(25 * k) + "%", 10, "#000", -34, 4);
  canvas.text({width / 2, 0}, unit, 11, "#000", -20, 30);
  for (std::size_t m = 0; m < order.size(); ++m) {
    std::vector<double> sorted = values[m];
    std::sort(sorted.begin(), sorted.end());
    Points curve{{0, 0}};
    const double n = static_cast<double>(sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      const double x = std::min(sorted[i], max_error) / max_error * width;
      curve.emplace_back(x, height * static_cast<double>(i) / n);
      curve.emplace_back(x, height * static_cast<double>(i + 1) / n);
      if (sorted[i] > max_error) break;
    }
    canvas.polyline(curve, categoryColour(m), 1.8);
    canvas.text({width + 0.2, height - 0.2 * static_cast<double>(m)}, order[m], 11, categoryColour(m));
  }
  return canvas;
}

int renderErrors(const CommandLine& cl) {
  std::vector<std::string> order;
  const auto errors = readPerPair(cl.get<std::string>("per-pair"), order);
  std::vector<std::vector<double>> t_cm, r_deg;
  for (const auto& name : order) {
    t_cm.emplace_back();
    r_deg.emplace_back();
    for (double v : errors.at(name).first) t_cm.back().push_back(100.0 * v);
    for (double v : errors.at(name).second) r_deg.back().push_back(v * 180.0 / M_PI);
  }
  std::vector<SvgCanvas> panels;
  panels.push_back(cdfPanel("translation error: fraction of pairs within x", "cm", cl.get<double>("max-error-cm"),
                            order, t_cm));
  panels.push_back(cdfPanel("rotation error: fraction of pairs within x", "deg", cl.get<double>("max-error-deg"),
                            order, r_deg));
  saveText(cl.get<std::string>("out"), sideBySide(panels));
  std::printf("wrote %s: error distributions of %zu methods\n", cl.get<std::string>("out").c_str(), order.size());
  return kExitOk;
}

int runRender(const std::vector<std::string>& args) {
  CommandLine cl("render", "REF CUR --out FIG.svg [--method M] [--interpolation I] [--guess x,y,theta] "
                           "[--truth x,y,theta] | --per-pair FILE --out FIG.svg",
                 "Draws SVG figures like Lee et al. (2013):\n"
                 "  REF CUR            four panels (Figures 13, 14, 16): the raw scans, the restored scans with the\n"
                 "                     restored beams marked, and REF with CUR at the pose found without and with\n"
                 "                     restoration (grey: CUR at --truth); grid every --grid metres\n"
                 "  --per-pair FILE    cumulative distributions of the translation and rotation errors per method\n"
                 "                     from `polarscan eval --per-pair FILE`");
  cl.positional("REF", "reference scan (PCD)", false).positional("CUR", "current scan (PCD)", false);
  cl.options()
      ("out", po::value<std::string>(), "output SVG file (required)")
      ("method", po::value<std::string>()->default_value("psm"), "matcher: psm, icp, icp2d, ndt2d")
      ("interpolation", po::value<std::string>()->default_value("linear"),
       "restoration interpolation: linear, nearest, polynomial, cartesian")
      ("guess", po::value<std::string>()->default_value("0,0,0"), "initial pose x,y,theta [m,m,rad]")
      ("truth", po::value<std::string>(), "true pose of CUR in REF x,y,theta [m,m,rad], drawn grey")
      ("grid", po::value<double>()->default_value(1.0), "grid spacing [m] (the paper's figures: 1 m)")
      ("scale", po::value<double>()->default_value(60.0), "pixels per metre")
      ("dot", po::value<double>()->default_value(1.6), "point radius [px]")
      ("per-pair", po::value<std::string>(), "per-pair TSV of polarscan eval")
      ("max-error-cm", po::value<double>()->default_value(20.0), "x range of the translation plot [cm]")
      ("max-error-deg", po::value<double>()->default_value(5.0), "x range of the rotation plot [deg]");
  if (!cl.parse(args)) return kExitOk;
  if (!cl.has("out")) throw UsageError("--out FIG.svg is required");
  if (!(cl.get<double>("grid") > 0.0) || !(cl.get<double>("scale") > 0.0))
    throw UsageError("--grid and --scale must be > 0");
  if (!(cl.get<double>("max-error-cm") > 0.0) || !(cl.get<double>("max-error-deg") > 0.0))
    throw UsageError("--max-error-cm and --max-error-deg must be > 0");
  if (cl.has("per-pair")) {
    if (cl.has("REF")) throw UsageError("give either REF CUR or --per-pair, not both");
    return renderErrors(cl);
  }
  if (!cl.has("REF") || !cl.has("CUR")) throw UsageError("give REF CUR (scan figure) or --per-pair FILE (error plot)");
  return renderScans(cl);
}

}  // namespace

POLARSCAN_COMMAND(render, "SVG figures: raw/restored/matched scans, error distributions per method", runRender);

}  // namespace apps
}  // namespace polarscan
