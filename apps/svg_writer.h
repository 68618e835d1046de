#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace polarscan {
namespace apps {

/** \brief A small SVG canvas in world coordinates (metres, x right, y up), as the paper's scan figures:
  * scans drawn from above with a metric grid. Sizes of marks and strokes are in pixels.
  *
  * Used by `polarscan restore --svg` and `polarscan render`.
  */
class SvgCanvas {
 public:
  /** \brief A canvas showing the world box [min, max] [m] at `pixels_per_metre` (default 100, > 0) with a
    * margin of `margin_px` pixels (default 20, >= 0) around it. */
  SvgCanvas(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double pixels_per_metre = 100.0,
            double margin_px = 20.0);

  /** \brief A canvas around `points` (non-finite ones ignored) padded by `pad` [m] (default 0.5); the box
    * always contains the origin (the sensor). */
  static SvgCanvas fitting(const std::vector<Eigen::Vector2d>& points, double pad = 0.5,
                           double pixels_per_metre = 100.0);

  /** \brief Grid lines every `spacing` [m] (> 0) across the box; the axes through the origin are darker. */
  void grid(double spacing, const std::string& colour = "#d8d8d8");
  /** \brief A filled dot of radius `radius_px` [px]. */
  void dot(const Eigen::Vector2d& p, double radius_px, const std::string& fill);
  /** \brief An unfilled circle of radius `radius_px` [px]. */
  void ring(const Eigen::Vector2d& p, double radius_px, const std::string& stroke, double width_px = 1.0);
  /** \brief An x-shaped cross of half-size `size_px` [px]. */
  void cross(const Eigen::Vector2d& p, double size_px, const std::string& stroke, double width_px = 1.5);
  /** \brief A straight line; `dash` is an SVG dash array such as "4,3" (empty: solid). */
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke, double width_px = 1.0,
            const std::string& dash = "");
  /** \brief A polyline through `points`, broken at non-finite points. */
  void polyline(const std::vector<Eigen::Vector2d>& points, const std::string& stroke, double width_px = 1.0);
  /** \brief A sensor marker: a triangle at `p` pointing along heading `theta` [rad]. */
  void sensor(const Eigen::Vector2d& p, double theta, const std::string& fill);
  /** \brief Text anchored at world point `p`, offset by (dx_px, dy_px) pixels (dy down). */
  void text(const Eigen::Vector2d& p, const std::string& label, double size_px = 12.0, const std::string& fill = "#000",
            double dx_px = 0.0, double dy_px = 0.0);
  /** \brief Text at a fixed pixel position from the canvas's top-left corner (titles, legends). */
  void caption(double x_px, double y_px, const std::string& label, double size_px = 12.0,
               const std::string& fill = "#000");

  double widthPx() const { return width_px_; }
  double heightPx() const { return height_px_; }
  /** \brief The SVG document. */
  std::string str() const;
  /** \brief Writes the document. \throws std::runtime_error naming `path` when it cannot be written. */
  void save(const std::string& path) const;

 private:
  double px(double x) const;
  double py(double y) const;
  Eigen::Vector2d min_;
  Eigen::Vector2d max_;
  double scale_;
  double margin_;
  double width_px_;
  double height_px_;
  std::string body_;
};

/** \brief A distinct colour for category `index` (segments, methods), cycling through 10 colours; none is
  * red, which is left for highlighted points (kHighlightColour). */
std::string categoryColour(std::size_t index);

/** \brief The colour of highlighted points, e.g. restored ones. */
constexpr const char* kHighlightColour = "#d62728";

/** \brief Text with &, <, > and quotes escaped for SVG/XML. */
std::string xmlEscape(const std::string& text);

}  // namespace apps
}  // namespace polarscan
