#include <polarscan/simulation/portable_random.h>

#include <cmath>
#include <stdexcept>

namespace polarscan {
namespace simulation {

double uniform01(std::mt19937& rng) {
  const std::uint64_t high = rng() >> 5;  // 27 bits
  const std::uint64_t low = rng() >> 6;   // 26 bits
  return static_cast<double>((high << 26) | low) * (1.0 / 9007199254740992.0);  // / 2^53
}

double uniformReal(std::mt19937& rng, double lo, double hi) {
  if (!(lo <= hi)) throw std::invalid_argument("uniformReal: lo must be <= hi");
  return lo + (hi - lo) * uniform01(rng);
}

int uniformInt(std::mt19937& rng, int lo, int hi) {
  if (lo > hi) throw std::invalid_argument("uniformInt: lo must be <= hi");
  const double span = static_cast<double>(hi) - static_cast<double>(lo) + 1.0;
  const int offset = static_cast<int>(std::floor(uniform01(rng) * span));
  return lo + offset;
}

double standardNormal(std::mt19937& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: the log stays finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::mt19937 seededEngine(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return std::mt19937(seq);
}

}  // namespace simulation
}  // namespace polarscan
