#include <polarscan/registration/polar_preprocessing.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polarscan {

namespace {

/** \brief Median of five values (a selection network of min/max, no branches). */
float medianOfFive(float a, float b, float c, float d, float e) {
  const auto sort2 = [](float& x, float& y) {
    const float lo = std::min(x, y);
    y = std::max(x, y);
    x = lo;
  };
  sort2(a, b);
  sort2(d, e);
  sort2(a, d);  // a is now the smallest of a, b, d, e: not the median
  sort2(b, e);  // e is now the largest of b, d, e (and a): not the median
  // The median of five is the median of b, c, d.
  sort2(b, c);
  sort2(c, d);
  sort2(b, c);
  return c;
}

}  // namespace

void medianFilterRanges(const std::vector<float>& in, int window, std::vector<float>& out) {
  const long n = static_cast<long>(in.size());
  out.resize(in.size());
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (window == 5 && n >= 2) {  // the reference width, the common case
    // Branch-free (the interior loop vectorises): NaN and -inf read as +inf, a +inf median is no return.
    const auto finite = [inf](float r) { return std::abs(r) < inf ? r : inf; };
    const float* r = in.data();
    float* o = out.data();
    for (long i = 2; i + 2 < n; ++i) {
      const float median = medianOfFive(finite(r[i - 2]), finite(r[i - 1]), finite(r[i]), finite(r[i + 1]), finite(r[i + 2]));
      o[i] = median < inf ? median : nan;
    }
    const auto at = [&](long k) { return finite(r[std::clamp(k, 0L, n - 1)]); };
    const auto end = [&](long i) {
      const float median = medianOfFive(at(i - 2), at(i - 1), at(i), at(i + 1), at(i + 2));
      o[i] = median < inf ? median : nan;
    };
    for (long i = 0; i < std::min(2L, n); ++i) end(i);
    for (long i = std::max(2L, n - 2); i < n; ++i) end(i);
    return;
  }
  const long half = std::max(0, window / 2);
  float buffer[16];
  for (long i = 0; i < n; ++i) {
    long count = 0;
    for (long k = i - half; k <= i + half; ++k) {
      const float r = in[static_cast<std::size_t>(std::clamp(k, 0L, n - 1))];
      float v = std::isfinite(r) ? r : inf;
      long j = count++;  // insertion sort: the window holds at most 15 values
      for (; j > 0 && buffer[j - 1] > v; --j) buffer[j] = buffer[j - 1];
      buffer[j] = v;
    }
    const float median = buffer[half];
    out[static_cast<std::size_t>(i)] = std::isfinite(median) ? median : nan;
  }
}

void segmentRanges(const std::vector<float>& range, const std::vector<std::uint8_t>& valid, double max_distance,
                   std::vector<int>& segment) {
  const std::size_t n = range.size();
  segment.assign(n, 0);
  int current = 0;          // id of the open segment, 0 when none is open
  std::size_t length = 0;   // readings in the open segment
  int next_id = 1;
  const auto close = [&](std::size_t last) {
    if (length == 1) segment[last] = 0;
    current = 0;
    length = 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) {
      if (current != 0) close(i - 1);
      continue;
    }
    bool joins = false;
    if (current != 0) {
      const double step = std::abs(range[i] - range[i - 1]);
      const bool on_line = length >= 2 && std::abs(range[i] - (2.0 * range[i - 1] - range[i - 2])) < max_distance;
      joins = step < max_distance || on_line;
      if (!joins) close(i - 1);
    }
    if (!joins) current = next_id++;
    segment[i] = current;
    ++length;
  }
  if (current != 0) close(n - 1);
}

void preprocessScan(const PolarScan& raw, const PsmPreprocessingConfig& config, PreprocessedScan& out) {
  out.geometry = raw.geometry;
  medianFilterRanges(raw.ranges, config.median_window, out.range);
  const std::size_t n = out.range.size();
  out.valid.resize(n);
  out.valid_count = 0;
  const float lo = static_cast<float>(config.range_min);
  const float hi = static_cast<float>(config.range_max);
  for (std::size_t i = 0; i < n; ++i) {
    const float r = out.range[i];
    out.valid[i] = (r > lo && r < hi) ? 1 : 0;  // NaN compares false
    out.valid_count += out.valid[i];
  }
  segmentRanges(out.range, out.valid, config.segment_max_distance, out.segment);
}

}  // namespace polarscan
