#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace polarscan {

/** \brief Parameters of a ProbabilityGrid (Olson 2009, Section III: the rasterised cost table). */
struct ProbabilityGridConfig {
  /** \brief Side of a cell [m]; the finest translation step of the correlative search; default 0.05;
    * range [0.001, 1]. */
  double resolution = 0.05;
  /** \brief Standard deviation of the Gaussian each return (or drawn segment) is blurred by [m]: the range
    * noise plus the sampling of a surface by beams 1 m apart; default 0.05; range > 0. */
  double sigma = 0.05;
  /** \brief Consecutive returns of a scan closer than this are joined by a line before blurring, so a wall
    * seen at a grazing angle or far away is a wall and not a row of dots [m]; default 0.5; range >= 0
    * (0: returns only). */
  double max_segment_length = 0.5;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate() const;
};

/** \brief A scan placed in the grid's frame: its returns in its sensor frame, in beam order (a non-finite
  * point breaks the polyline), and the pose of that sensor (x [m], y [m], theta [rad]). */
struct PlacedScan {
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
};

/** \brief How likely a return is at each cell, for the correlative scan matcher: the maximum over the
  * reference's returns (and the lines between neighbouring returns) of exp(-d^2 / (2 sigma^2)), d the
  * distance to the cell's centre; stored as 0 to 255. The grid spans the returns plus 3 sigma. */
class ProbabilityGrid {
 public:
  /** \throws std::invalid_argument for parameters out of range. */
  ProbabilityGrid(const std::vector<PlacedScan>& scans, const ProbabilityGridConfig& config = ProbabilityGridConfig());

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return config_.resolution; }
  /** \brief The grid-frame position of the lower corner of cell (0, 0) [m]. */
  const Eigen::Vector2d& origin() const { return origin_; }
  /** \brief The value of cell (ix, iy), 0 outside the grid. */
  std::uint8_t value(int ix, int iy) const {
    return ix < 0 || iy < 0 || ix >= width_ || iy >= height_ ? 0 : cells_[static_cast<std::size_t>(iy) * width_ + ix];
  }
  /** \brief Row-major cells, width() per row. */
  const std::vector<std::uint8_t>& cells() const { return cells_; }
  const ProbabilityGridConfig& getConfig() const { return config_; }

 private:
  /** \brief Raises the cells near the segment a-b (grid frame) to the kernel of their distance. */
  void stamp(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

  ProbabilityGridConfig config_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  int kernel_radius_ = 0;
  std::vector<std::uint8_t> cells_;
  /** \brief The kernel by squared distance in 1/16 of a squared cell; its last entry (beyond) is 0. */
  std::vector<std::uint8_t> kernel_;
};

}  // namespace polarscan
