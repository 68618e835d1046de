#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace polarscan {
namespace apps {

ProgressBar::ProgressBar(std::string unit)
    : unit_(std::move(unit)), start_(Clock::now()), enabled_(::isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fputs("\n", stderr);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed < 1.0 || (done < total && elapsed - last_ < 0.1)) return;
  last_ = elapsed;
  shown_ = true;
  const int width = 30;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(fraction * width);
  const double eta = done > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %s, %3.0f%%, %.0f s left ", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total, unit_.c_str(), 100.0 * fraction, eta);
  std::fflush(stderr);
}

}  // namespace apps
}  // namespace polarscan
