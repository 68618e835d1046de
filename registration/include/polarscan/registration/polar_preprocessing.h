#pragma once

#include <cstdint>
#include <vector>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/registration/psm_config.h>

namespace polarscan {

/** \brief A scan ready for matching: filtered ranges, validity and segments on the scan's own grid. */
struct PreprocessedScan {
  ScanGeometry geometry;
  /** \brief Median-filtered ranges [m], one per beam (NaN for no return). */
  std::vector<float> range;
  /** \brief 1 where the filtered range lies strictly inside (range_min, range_max), else 0. */
  std::vector<std::uint8_t> valid;
  /** \brief Segment id per beam; 0 marks invalid readings and single-point segments (never interpolated). */
  std::vector<int> segment;
  /** \brief Number of valid beams. */
  std::size_t valid_count = 0;
};

/** \brief Median filter of width `window` (odd), ends repeated; NaN ("no return") sorts as +infinity, so a
  * reading is kept only when most of its window returned. `out` must not alias `in`.
  */
void medianFilterRanges(const std::vector<float>& in, int window, std::vector<float>& out);

/** \brief Splits valid readings into segments (psm-reference.md, Preprocessing 3): a segment breaks at an
  * invalid reading, or where |r_i - r_{i-1}| >= max_distance and the extrapolation 2 r_{i-1} - r_{i-2}
  * misses r_i by max_distance too; single-point segments become segment 0.
  */
void segmentRanges(const std::vector<float>& range, const std::vector<std::uint8_t>& valid, double max_distance,
                   std::vector<int>& segment);

/** \brief Median filter, range limits and segmentation of a raw scan (reuses `out`'s buffers).
  * `config` must be resolved (range_max > 0).
  */
void preprocessScan(const PolarScan& raw, const PsmPreprocessingConfig& config, PreprocessedScan& out);

}  // namespace polarscan
