#pragma once

#include <cstdint>
#include <random>

namespace polarscan {
namespace simulation {

/** \brief Distributions with a fixed algorithm, so a std::mt19937 seed gives the same numbers with every
  * standard library (std::uniform_real_distribution and std::normal_distribution are implementation-defined;
  * std::mt19937 and std::seed_seq are fully specified by the standard).
  */

/** \brief Uniform double in [0, 1) from two 32-bit draws (53 random bits). */
double uniform01(std::mt19937& rng);

/** \brief Uniform double in [lo, hi) [unit of lo/hi]; lo <= hi. */
double uniformReal(std::mt19937& rng, double lo, double hi);

/** \brief Uniform integer in [lo, hi] (inclusive); lo <= hi. */
int uniformInt(std::mt19937& rng, int lo, int hi);

/** \brief Standard normal variate (Box-Muller, cosine branch; two uniform draws per call, no hidden state). */
double standardNormal(std::mt19937& rng);

/** \brief An engine seeded from (seed, stream) through std::seed_seq: one independent stream per pair index. */
std::mt19937 seededEngine(std::uint64_t seed, std::uint64_t stream);

}  // namespace simulation
}  // namespace polarscan
