#include <polarscan/io/saturation.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace polarscan {
namespace io {

namespace {

std::string metres(float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr) + " m";
}

std::string span(float lowest, float highest) {
  return lowest == highest ? metres(lowest) : metres(lowest) + " to " + metres(highest);
}

void require(bool ok, const char* name, const char* range, double value) {
  if (!ok)
    throw std::invalid_argument(std::string("SaturationDetection::") + name + " must be " + range + ", got " +
                                std::to_string(value));
}

void validate(const SaturationDetection& d) {
  require(d.cluster_width > 0.0f, "cluster_width", "> 0", d.cluster_width);
  require(d.background_width > 0.0f, "background_width", "> 0", d.background_width);
  require(d.min_readings >= 1, "min_readings", ">= 1", static_cast<double>(d.min_readings));
  require(d.min_peak_ratio > 1.0f, "min_peak_ratio", "> 1", d.min_peak_ratio);
  require(d.max_above_fraction >= 0.0f && d.max_above_fraction <= 1.0f, "max_above_fraction", "in [0, 1]",
          d.max_above_fraction);
  require(d.min_bearing_spread >= 0.0f, "min_bearing_spread", ">= 0", d.min_bearing_spread);
}

/** \brief Bins in `metres` (rounded; from kLimit on, one more than the histogram can hold). */
std::size_t binsIn(double metres) {
  constexpr double kBins = SaturationHistogram::kLimit / SaturationHistogram::kBinWidth;
  return static_cast<std::size_t>(std::lround(std::min(metres / SaturationHistogram::kBinWidth, kBins + 1.0)));
}

}  // namespace

std::string describe(const Saturation& s) {
  switch (s.source) {
    case SaturationSource::kCluster:
      return metres(s.value) + ", a cluster of " + std::to_string(s.readings) + " readings of " +
             std::to_string(s.total_readings) + " at " + span(s.value, s.highest) + " (" +
             std::to_string(s.mode_readings) + " at " + metres(s.mode) + "): readings at or above it are no return";
    case SaturationSource::kParam:
      return metres(s.value) + ", PARAM " + s.param + " (line " + std::to_string(s.param_line) + "; " +
             (s.readings == 0 ? std::string("no reading reaches it")
                              : std::to_string(s.readings) + " readings at or above it, up to " + metres(s.highest)) +
             "): readings at or above it are no return";
    case SaturationSource::kNone:
      break;
  }
  return "none (" +
         (s.rejected.empty() ? std::string("no cluster of readings at the top of the range, no PARAM robot_front_laser_max")
                             : s.rejected) +
         "): only the listed codes are no return";
}

void SaturationHistogram::add(float range, double bearing) {
  if (!std::isfinite(range) || range <= 0.0f) return;
  ++total_;
  highest_ = std::max(highest_, range);
  if (range >= kLimit) {
    ++beyond_;
    return;
  }
  const std::size_t k = static_cast<std::size_t>(std::lround(static_cast<double>(range) / kBinWidth));
  if (k >= bins_.size()) bins_.resize(k + 1);
  Bin& b = bins_[k];
  ++b.count;
  b.lowest = std::min(b.lowest, range);
  b.bearing_sum += bearing;
  b.bearing_squares += bearing * bearing;
}

void SaturationHistogram::add(const LaserScan& scan) {
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    add(scan.ranges[i], scan.angle_min + static_cast<double>(i) * scan.angle_increment);
}

void SaturationHistogram::addStatedMaximum(const std::string& name, float value, std::size_t line) {
  if (!std::isfinite(value) || value <= 0.0f || value <= stated_) return;
  stated_name_ = name;
  stated_ = value;
  stated_line_ = line;
}

bool SaturationHistogram::findCluster(const SaturationDetection& d, Saturation& s) const {
  const std::size_t reach = binsIn(d.cluster_width), band = binsIn(d.background_width);
  std::vector<std::uint64_t> below;
  // The background under bin k: the median count of the `band` bins that end `reach` bins below k.
  auto background = [&](std::size_t k) -> double {
    below.clear();
    for (std::size_t j = k > reach + band ? k - reach - band : 0; j + reach < k; ++j) below.push_back(bins_[j].count);
    if (below.empty()) return 1.0;
    std::nth_element(below.begin(), below.begin() + below.size() / 2, below.end());
    return std::max<double>(1.0, static_cast<double>(below[below.size() / 2]));
  };
  std::size_t top = bins_.size();
  double threshold = 0.0;  // min_peak_ratio times the background under the top
  for (std::size_t k = bins_.size(); k-- > 0;) {
    if (bins_[k].count < d.min_readings) continue;
    threshold = d.min_peak_ratio * background(k);
    if (static_cast<double>(bins_[k].count) >= threshold) {
      top = k;
      break;
    }
  }
  if (top == bins_.size()) return false;
  std::size_t bottom = top;
  for (std::size_t k = top > reach ? top - reach : 0; k < top; ++k) {
    if (static_cast<double>(bins_[k].count) >= threshold) {
      bottom = k;
      break;
    }
  }
  std::uint64_t cluster = 0, mode = 0;
  double sum = 0.0, squares = 0.0;
  std::size_t mode_bin = top;
  for (std::size_t k = bottom; k <= top; ++k) {
    cluster += bins_[k].count;
    sum += bins_[k].bearing_sum;
    squares += bins_[k].bearing_squares;
    if (bins_[k].count > mode) mode = bins_[k].count, mode_bin = k;
  }
  std::uint64_t above = beyond_;
  for (std::size_t k = top + 1; k < bins_.size(); ++k) above += bins_[k].count;
  const double n = static_cast<double>(cluster);
  const double spread = std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n)));
  const std::string pile =
      "the pile of " + std::to_string(cluster) + " readings at " + span(bins_[bottom].lowest, bins_[top].lowest);
  if (static_cast<double>(above) > d.max_above_fraction * n) {
    s.rejected = pile + " is not at the top: " + std::to_string(above) + " readings lie above it";
    return false;
  }
  if (spread < d.min_bearing_spread) {
    s.rejected = pile + " comes from one direction (bearings spread by " +
                 std::to_string(static_cast<int>(std::lround(spread * 180.0 / M_PI))) + " deg)";
    return false;
  }
  s.source = SaturationSource::kCluster;
  s.value = bins_[bottom].lowest;
  s.readings = static_cast<std::size_t>(cluster + above);
  s.highest = highest_;
  s.mode = static_cast<float>(static_cast<double>(mode_bin) * kBinWidth);
  s.mode_readings = static_cast<std::size_t>(mode);
  return true;
}

bool SaturationHistogram::useStatedMaximum(const SaturationDetection& d, Saturation& s) const {
  if (stated_ <= 0.0f) return false;
  std::uint64_t at_or_above = beyond_;
  float lowest = beyond_ > 0 ? static_cast<float>(kLimit) : highest_;
  for (std::size_t k = std::min(binsIn(stated_), bins_.size()); k < bins_.size(); ++k) {
    at_or_above += bins_[k].count;
    lowest = std::min(lowest, bins_[k].lowest);
  }
  const std::string stated = "PARAM " + stated_name_ + " " + metres(stated_) + " (line " + std::to_string(stated_line_) + ")";
  if (at_or_above > 0 && highest_ - lowest > d.cluster_width) {
    s.rejected += (s.rejected.empty() ? "" : "; ") + stated + " ignored: " + std::to_string(at_or_above) +
                  " readings at or above it spread over " + span(lowest, highest_);
    return false;
  }
  s.source = SaturationSource::kParam;
  s.value = stated_;
  s.readings = static_cast<std::size_t>(at_or_above);
  if (at_or_above > 0) s.highest = highest_;
  s.param = stated_name_;
  s.param_line = stated_line_;
  return true;
}

Saturation SaturationHistogram::find(const SaturationDetection& detection) const {
  validate(detection);
  Saturation s;
  s.total_readings = total_;
  if (!findCluster(detection, s)) useStatedMaximum(detection, s);
  return s;
}

}  // namespace io
}  // namespace polarscan
