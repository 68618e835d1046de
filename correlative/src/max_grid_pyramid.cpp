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
  // Level h from level h - 1: the block [x, x + 2^h) is the blocks of h - 1 at x and x + 2^(h - 1). Level h
  // is padded by 2^(h - 1) more cells than h - 1, so padded index i of h reads indices i - half and i of h - 1.
  const auto maxOfShifted = [](const std::uint8_t* in, int n, int half, std::uint8_t* out) {  // n + half outputs
    for (int i = 0; i < std::min(half, n); ++i) out[i] = in[i];
    for (int i = half; i < n; ++i) out[i] = std::max(in[i - half], in[i]);
    for (int i = std::max(n, half); i < n + half; ++i) out[i] = i - half < n ? in[i - half] : 0;
  };
  for (int h = 1; h < depth; ++h) {
    const int half = 1 << (h - 1);
    const Level& p = levels_[static_cast<std::size_t>(h - 1)];
    Level& l = levels_[static_cast<std::size_t>(h)];
    l.pad = (1 << h) - 1;
    l.width = p.width + half;
    l.height = p.height + half;
    // Along x, row by row, then along y, column by column (through a transposed buffer).
    std::vector<std::uint8_t> along_x(static_cast<std::size_t>(l.width) * p.height);
    for (int y = 0; y < p.height; ++y)
      maxOfShifted(&p.cells[static_cast<std::size_t>(y) * p.width], p.width, half,
                   &along_x[static_cast<std::size_t>(y) * l.width]);
    l.cells.assign(static_cast<std::size_t>(l.width) * l.height, 0);
    for (int y = 0; y < l.height; ++y) {
      std::uint8_t* out = &l.cells[static_cast<std::size_t>(y) * l.width];
      const std::uint8_t* a = y - half >= 0 && y - half < p.height ? &along_x[static_cast<std::size_t>(y - half) * l.width] : nullptr;
      const std::uint8_t* b = y < p.height ? &along_x[static_cast<std::size_t>(y) * l.width] : nullptr;
      if (a && b)
        for (int x = 0; x < l.width; ++x) out[x] = std::max(a[x], b[x]);
      else if (a || b)
        std::copy(a ? a : b, (a ? a : b) + l.width, out);
    }
  }
}

}  // namespace polarscan
