#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/slam/pose2.h>

namespace polarscan {
namespace slam {

/** \brief Parameters of the occupancy grid (log-odds, Thrun et al. "Probabilistic Robotics" Ch. 9). */
struct OccupancyGridConfig {
  /** \brief Cell size [m]; default 0.05; range > 0. */
  double resolution = 0.05;
  /** \brief Log-odds added to the cell of a return; default 0.85 (p = 0.7); range > 0. */
  double hit_log_odds = 0.85;
  /** \brief Log-odds added to each cell a ray passes through (negative); default -0.4 (p = 0.4); range < 0. */
  double miss_log_odds = -0.4;
  /** \brief Log-odds are clamped to +-this; default 5; range > 0. */
  double clamp_log_odds = 5.0;
  /** \brief Returns beyond this range are not inserted [m]; default 30; range > 0. */
  double max_range = 30.0;
  /** \brief Margin around the inserted rays [m]; default 1; range >= 0. */
  double margin = 1.0;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief An occupancy grid built from scans at known poses by ray casting (Bresenham): every cell a beam
  * crosses gets miss_log_odds, the cell of its return hit_log_odds. Beams with no return are not cast.
  * Cell (0, 0) is the lower left; origin() is its lower left corner in the world frame.
  */
class OccupancyGrid {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  explicit OccupancyGrid(const OccupancyGridConfig& config = OccupancyGridConfig());

  /** \brief Sizes the grid to cover all returns of `scans` at `poses` (same count) and inserts them.
    * \throws std::invalid_argument when the counts differ or the extent exceeds 2^14 cells a side. */
  void build(const std::vector<PolarScan>& scans, const std::vector<Pose2>& poses);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return config_.resolution; }
  /** \brief World position of the lower left corner of cell (0, 0) [m]. */
  const Eigen::Vector2d& origin() const { return origin_; }
  /** \brief Log-odds of cell (x, y); 0 = unknown. */
  float logOdds(int x, int y) const { return cells_[static_cast<std::size_t>(y) * width_ + x]; }
  /** \brief Whether a beam touched cell (x, y). */
  bool observed(int x, int y) const { return seen_[static_cast<std::size_t>(y) * width_ + x] != 0; }
  /** \brief Occupancy probability 1 - 1 / (1 + exp(l)) of cell (x, y). */
  double probability(int x, int y) const;
  /** \brief Cell indices of a world point (may lie outside the grid). */
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;

  /** \brief The grid as an 8-bit image, top row first (image y down): 0 occupied (p > 0.65), 254 free
    * (p < 0.196), 205 unknown, as ROS map_server's trinary mode reads it. */
  std::vector<std::uint8_t> image() const;

 private:
  void castRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to);
  void add(int x, int y, double log_odds);

  OccupancyGridConfig config_;
  int width_ = 0;
  int height_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<float> cells_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace slam
}  // namespace polarscan
