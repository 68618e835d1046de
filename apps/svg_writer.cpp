#include "svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <polarscan/io/atomic_file.h>
#include <polarscan/io/format_error.h>

namespace polarscan {
namespace apps {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}
}  // namespace

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string categoryColour(std::size_t index) {
  // Tableau 10 with its red and pink swapped for teal and lilac: red marks highlighted points (restored).
  static const char* const kPalette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#76b7b2",
                                         "#edc948", "#9c755f", "#d4a6c8", "#bab0ac", "#499894"};
  return kPalette[index % 10];
}

SvgCanvas::SvgCanvas(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double pixels_per_metre, double margin_px)
    : min_(min), max_(max), scale_(pixels_per_metre), margin_(margin_px) {
  if (!(pixels_per_metre > 0.0) || !(margin_px >= 0.0) || !(max.x() > min.x()) || !(max.y() > min.y()))
    throw std::invalid_argument("SvgCanvas: empty box or non-positive scale");
  width_px_ = 2.0 * margin_ + (max_.x() - min_.x()) * scale_;
  height_px_ = 2.0 * margin_ + (max_.y() - min_.y()) * scale_;
}

SvgCanvas SvgCanvas::fitting(const std::vector<Eigen::Vector2d>& points, double pad, double pixels_per_metre) {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(pad);
  return SvgCanvas(lo - margin, hi + margin, pixels_per_metre);
}

double SvgCanvas::px(double x) const { return margin_ + (x - min_.x()) * scale_; }
double SvgCanvas::py(double y) const { return margin_ + (max_.y() - y) * scale_; }

void SvgCanvas::grid(double spacing, const std::string& colour) {
  if (!(spacing > 0.0)) throw std::invalid_argument("SvgCanvas::grid: spacing must be > 0");
  const std::string axis = "#909090";
  for (long k = static_cast<long>(std::ceil(min_.x() / spacing)); k * spacing <= max_.x(); ++k)
    line({k * spacing, min_.y()}, {k * spacing, max_.y()}, k == 0 ? axis : colour, 0.8);
  for (long k = static_cast<long>(std::ceil(min_.y() / spacing)); k * spacing <= max_.y(); ++k)
    line({min_.x(), k * spacing}, {max_.x(), k * spacing}, k == 0 ? axis : colour, 0.8);
}

void SvgCanvas::dot(const Eigen::Vector2d& p, double radius_px, const std::string& fill) {
  if (!p.allFinite()) return;
  body_ += "<circle cx=\"" + num(px(p.x())) + "\" cy=\"" + num(py(p.y())) + "\" r=\"" + num(radius_px) +
           "\" fill=\"" + fill + "\"/>\n";
}

void SvgCanvas::ring(const Eigen::Vector2d& p, double radius_px, const std::string& stroke, double width_px) {
  if (!p.allFinite()) return;
  body_ += "<circle cx=\"" + num(px(p.x())) + "\" cy=\"" + num(py(p.y())) + "\" r=\"" + num(radius_px) +
           "\" fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width_px) + "\"/>\n";
}

void SvgCanvas::cross(const Eigen::Vector2d& p, double size_px, const std::string& stroke, double width_px) {
  if (!p.allFinite()) return;
  const double x = px(p.x()), y = py(p.y());
  body_ += "<path d=\"M" + num(x - size_px) + " " + num(y - size_px) + " L" + num(x + size_px) + " " +
           num(y + size_px) + " M" + num(x - size_px) + " " + num(y + size_px) + " L" + num(x + size_px) + " " +
           num(y - size_px) + "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width_px) + "\" fill=\"none\"/>\n";
}

void SvgCanvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke, double width_px,
                     const std::string& dash) {
  if (!a.allFinite() || !b.allFinite()) return;
  body_ += "<line x1=\"" + num(px(a.x())) + "\" y1=\"" + num(py(a.y())) + "\" x2=\"" + num(px(b.x())) + "\" y2=\"" +
           num(py(b.y())) + "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width_px) + "\"" +
           (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/>\n";
}

void SvgCanvas::polyline(const std::vector<Eigen::Vector2d>& points, const std::string& stroke, double width_px) {
  std::string run;
  std::size_t run_length = 0;
  const auto flush = [&] {
    if (run_length >= 2)
      body_ += "<polyline points=\"" + run + "\" fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" +
               num(width_px) + "\"/>\n";
    run.clear();
    run_length = 0;
  };
  for (const auto& p : points) {
    if (!p.allFinite()) {
      flush();
      continue;
    }
    run += (run.empty() ? "" : " ") + num(px(p.x())) + "," + num(py(p.y()));
    ++run_length;
  }
  flush();
}

void SvgCanvas::sensor(const Eigen::Vector2d& p, double theta, const std::string& fill) {
  if (!p.allFinite() || !std::isfinite(theta)) return;
  const double size = 9.0;  // px, nose to tail
  const double x = px(p.x()), y = py(p.y());
  const auto corner = [&](double angle, double r) {
    return num(x + r * std::cos(angle)) + "," + num(y - r * std::sin(angle));
  };
  body_ += "<polygon points=\"" + corner(theta, size) + " " + corner(theta + 2.5, 0.6 * size) + " " +
           corner(theta - 2.5, 0.6 * size) + "\" fill=\"" + fill + "\"/>\n";
}

void SvgCanvas::text(const Eigen::Vector2d& p, const std::string& label, double size_px, const std::string& fill,
                     double dx_px, double dy_px) {
  if (!p.allFinite()) return;
  caption(px(p.x()) + dx_px, py(p.y()) + dy_px, label, size_px, fill);
}

void SvgCanvas::caption(double x_px, double y_px, const std::string& label, double size_px, const std::string& fill) {
  body_ += "<text x=\"" + num(x_px) + "\" y=\"" + num(y_px) + "\" font-family=\"sans-serif\" font-size=\"" +
           num(size_px) + "\" fill=\"" + fill + "\">" + xmlEscape(label) + "</text>\n";
}

std::string SvgCanvas::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         num(width_px_) + "\" height=\"" + num(height_px_) + "\" viewBox=\"0 0 " + num(width_px_) + " " +
         num(height_px_) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n" + body_ + "</svg>\n";
}

void SvgCanvas::save(const std::string& path) const {
  io::AtomicFile out(path);
  out.stream() << str();
  try {
    out.commit();
  } catch (const io::FormatError&) {
    throw std::runtime_error("cannot write SVG file '" + path + "'");
  }
}

}  // namespace apps
}  // namespace polarscan
