#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace polarscan {
namespace apps {

/** \brief A progress bar on stderr (only on a terminal, only once a run has taken a second). */
class ProgressBar {
 public:
  /** \brief \param unit what is counted, e.g. "matches", "scans". */
  explicit ProgressBar(std::string unit = "matches");
  ~ProgressBar();
  void update(std::size_t done, std::size_t total);

 private:
  using Clock = std::chrono::steady_clock;
  std::string unit_;
  Clock::time_point start_;
  bool enabled_;
  bool shown_ = false;
  double last_ = 0.0;
};

}  // namespace apps
}  // namespace polarscan
