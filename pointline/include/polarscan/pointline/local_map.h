#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <polarscan/pointline/line_field.h>

namespace polarscan {

/** \brief Parameters of a LocalMap. */
struct LocalMapConfig {
  /** \brief Side of a grid cell [m]; the line near a point is fitted to the 2 x 2 cells around it, so it
    * spans 1 to 2 cells; default 0.1 (0.05 leaves too few returns per line on MIT CSAIL, docs/slam.md);
    * range > 0. */
  double cell_size = 0.1;
  /** \brief Fewest points a line is fitted to; default 3; range >= 2. */
  std::size_t min_points = 3;
  /** \brief Largest ratio of the smaller to the larger eigenvalue of the points' scatter for a line (above:
    * a corner or clutter, no line) [fraction]; default 0.2 (a right-angle corner of equal arms: 0.25; 0.1
    * rejects a tenth of the MIT CSAIL scans' lines as range noise); range (0, 1]. */
  double max_flatness = 0.2;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief The returns of several scans in one frame, accumulated as first and second moments per grid
  * cell: the line near a point is the principal axis of the moments of the 2 x 2 cells around it, weighted
  * bilinearly by the point's place between their centres (so the line moves continuously with the point).
  * The range noise of every scan inserted averages out: the reason scan-to-map alignment beats
  * scan-to-scan.
  */
class LocalMap : public LineField {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit LocalMap(const LocalMapConfig& config = LocalMapConfig());

  /** \brief Removes every point. */
  void clear();
  /** \brief Inserts the returns of a scan, `points` in the sensor frame [m], taken at `pose` (sensor in the
    * map frame [m, m, rad]). */
  void insert(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& pose);
  /** \brief The line near `point` (map frame [m]), or none where too few points or no line (a corner). */
  std::optional<MapLine> line(const Eigen::Vector2d& point) const override;

  std::size_t pointCount() const { return points_; }
  std::size_t scanCount() const { return scans_; }
  const LocalMapConfig& getConfig() const { return config_; }

 private:
  struct Moments {
    double n = 0.0, x = 0.0, y = 0.0, xx = 0.0, xy = 0.0, yy = 0.0;
    double count = 0.0;  ///< unweighted points (in sums only)
  };
  /** \brief The cell (ix, iy), nullptr when it holds no point. */
  const Moments* find(long ix, long iy) const;
  /** \brief The cell (ix, iy), created empty when absent. */
  Moments& cell(long ix, long iy);
  std::size_t slot(long ix, long iy) const;
  void grow();

  LocalMapConfig config_;
  /** \brief Open addressing with linear probing, a power of two slots (the map is rebuilt for every
    * keyframe: std::unordered_map's lookups were a third of the odometry's time). */
  struct Slot {
    long ix = 0, iy = 0;
    bool used = false;
    Moments moments;
  };
  std::vector<Slot> slots_;
  std::size_t used_ = 0;
  std::size_t points_ = 0;
  std::size_t scans_ = 0;
};

}  // namespace polarscan
