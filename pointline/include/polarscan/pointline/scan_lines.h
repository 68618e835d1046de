#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <polarscan/pointline/line_field.h>

namespace polarscan {

/** \brief Parameters of ScanLines. */
struct ScanLinesConfig {
  /** \brief The nearest return farther than this from a query point gives no line [m]; default 0.5 (a match
    * a few decimetres off still finds its lines; 0.3, CSM's max_correspondence_dist, scores 0.6 points higher
    * on the Radish acapulco and edmonton keyframe pairs and 0.3 lower on infinite-corridor); range > 0. */
  double search_radius = 0.5;
  /** \brief Two neighbouring returns are a surface when they lie at most this far apart [m], or at most
    * segment_ratio times the nearer one's range (a wall seen at a grazing angle far away); farther apart,
    * they are a depth jump (a person before a wall, a door frame), no line; default 0.3; range > 0. */
  double segment_length = 0.3;
  /** \brief See segment_length [fraction of the range]; default 0.1 (a wall at up to 80 deg incidence
    * under 1 deg beams); range >= 0. */
  double segment_ratio = 0.1;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The lines of one scan as PL-ICP takes them (Censi 2008, Section III): the line near a point runs
  * through the scan's nearest return and the nearer of that return's two neighbours in beam order. The
  * field for a scan-to-scan point-to-line alignment (refineScan()), where a LocalMap has too few returns
  * per cell to fit lines.
  */
class ScanLines : public LineField {
 public:
  /** \brief `returns`: the scan in its frame [m] in beam order, non-finite entries for no return (a break
    * in the polyline). \throws std::invalid_argument for parameters out of range. */
  explicit ScanLines(const std::vector<Eigen::Vector2d>& returns, const ScanLinesConfig& config = ScanLinesConfig());

  std::optional<MapLine> line(const Eigen::Vector2d& point) const override;

  const ScanLinesConfig& getConfig() const { return config_; }

 private:
  bool isSurface(std::size_t a, std::size_t b) const;

  ScanLinesConfig config_;
  std::vector<Eigen::Vector2d> returns_;
  /** \brief The finite returns' bearings [rad], ascending, and their indices into returns_: the nearest
    * return is searched outwards from a point's bearing (Censi 2008's projective start). */
  std::vector<double> bearings_;
  std::vector<std::size_t> order_;
};

}  // namespace polarscan
