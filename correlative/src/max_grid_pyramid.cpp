#include <polarscan/correlative/max_grid_pyramid.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace polarscan {

MaxGridPyramid::MaxGridPyramid(const ProbabilityGrid& grid, int depth) {
  if (depth < 1 || depth > 16)
    throw std::invalid_argument("correlative depth = " + std::to_string(depth) + " is out of range (1 to 16)");
  levels_.resize(static_cast<std::size_t>(depth));
  levels_[0] = {0, grid.width(), grid.height(), grid.cells()};
  // Level h from level h - 1: the block [x, x + 2^h) is the blocks of h - 1 at x and x + 2^(h - 1).
  for (int h = 1; h < depth; ++h) {
    const int half = 1 << (h - 1);
    Level& l = levels_[static_cast<std::size_t>(h)];
    l.pad = (1 << h) - 1;
    l.width = grid.width() + l.pad;
    l.height = grid.height() + l.pad;
    // The maximum along x into a row buffer first, then along y.
    std::vector<std::uint8_t> along_x(static_cast<std::size_t>(l.width) * levels_[h - 1].height);
    const Level& p = levels_[static_cast<std::size_t>(h - 1)];
    for (int y = 0; y < p.height; ++y)
      for (int ix = 0; ix < l.width; ++ix) {
        const int x = ix - l.pad;
        along_x[static_cast<std::size_t>(y) * l.width + ix] =
            std::max(value(h - 1, x, y - p.pad), value(h - 1, x + half, y - p.pad));
      }
    l.cells.assign(static_cast<std::size_t>(l.width) * l.height, 0);
    const auto row = [&](int y) -> int { return y + p.pad; };  // a row of along_x, grid index y
    for (int iy = 0; iy < l.height; ++iy) {
      const int y = iy - l.pad;
      const int a = row(y), b = row(y + half);
      for (int ix = 0; ix < l.width; ++ix) {
        const std::uint8_t va = a >= 0 && a < p.height ? along_x[static_cast<std::size_t>(a) * l.width + ix] : 0;
        const std::uint8_t vb = b >= 0 && b < p.height ? along_x[static_cast<std::size_t>(b) * l.width + ix] : 0;
        l.cells[static_cast<std::size_t>(iy) * l.width + ix] = std::max(va, vb);
      }
    }
  }
}

}  // namespace polarscan
