#pragma once

#include <cstdint>
#include <vector>

#include <polarscan/correlative/probability_grid.h>

namespace polarscan {

/** \brief The bounds of branch and bound (Hess et al. 2016, Section V.C, "precomputation grids"): level h
  * holds, at cell (x, y), the maximum of the probability grid over the 2^h x 2^h cells [x, x + 2^h) x
  * [y, y + 2^h). A scan's mean over level h at a translation is then an upper bound of its score at every
  * translation of that block. Level 0 is the grid itself. */
class MaxGridPyramid {
 public:
  /** \brief Builds `depth` levels (1 to 16) of `grid`. \throws std::invalid_argument for another depth. */
  MaxGridPyramid(const ProbabilityGrid& grid, int depth);

  int depth() const { return static_cast<int>(levels_.size()); }
  /** \brief The value at cell (x, y) of `level` (cells of the grid's indexing; 0 where no cell of the block
    * lies in the grid). */
  std::uint8_t value(int level, int x, int y) const {
    const Level& l = levels_[level];
    const int ix = x + l.pad, iy = y + l.pad;
    return ix < 0 || iy < 0 || ix >= l.width || iy >= l.height ? 0
                                                                : l.cells[static_cast<std::size_t>(iy) * l.width + ix];
  }

 private:
  /** \brief A level, padded by 2^h - 1 cells below each axis (blocks that start outside the grid). */
  struct Level {
    int pad = 0;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> cells;
  };
  std::vector<Level> levels_;
};

}  // namespace polarscan
