#include <polarscan/slam/timestamps.h>

#include <algorithm>
#include <cmath>

namespace polarscan {
namespace slam {

TimestampCheck checkTimestamps(const std::vector<double>& times) {
  TimestampCheck c;
  c.scans = times.size();
  std::vector<double> finite;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (std::isfinite(times[i])) finite.push_back(times[i]);
    const bool follows = i == 0 ? std::isfinite(times[i]) : timestampFollows(times[i - 1], times[i]);
    if (follows) continue;
    if (!std::isfinite(times[i]))
      ++c.non_finite;
    else if (i > 0 && times[i] == times[i - 1])
      ++c.repeated;
    else if (i > 0 && times[i] < times[i - 1])
      ++c.decreasing;
    // else: the first finite time after a non-finite one, already counted with that one
    if (c.first_bad == 0 && !c.usable()) c.first_bad = i;
  }
  std::sort(finite.begin(), finite.end());
  c.distinct = static_cast<std::size_t>(std::unique(finite.begin(), finite.end()) - finite.begin());
  return c;
}

std::string TimestampCheck::describe() const {
  if (usable()) return "timestamps: " + std::to_string(scans) + " scans, strictly increasing";
  std::string text = "timestamps: " + std::to_string(repeated) + " of " + std::to_string(scans) +
                     " scans repeat the previous scan's time, " + std::to_string(decreasing) + " go back";
  if (non_finite > 0) text += ", " + std::to_string(non_finite) + " are not finite";
  return text + ", " + std::to_string(distinct) + " distinct, the first at scan " + std::to_string(first_bad);
}

}  // namespace slam
}  // namespace polarscan
