#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <polarscan/simulation/ray_caster.h>
#include <polarscan/simulation/scan_pair.h>
#include <polarscan/simulation/scene_family.h>

namespace polarscan {
namespace simulation {

/** \brief What the pair generator simulates. Every field has a usable default; validate() checks ranges. */
struct PairGeneratorConfig {
  /** \brief The scanner: beam grid, range limits and range noise (sensor.noise_sigma [m], default 0.01;
    * sensor.range_max [m] is the maximum range). Default: the paper's UTM-30LX at 1 deg (181 beams / 180 deg).
    * Other presets: RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx) (1081 / 270 deg),
    * RangeSensor::fromModel(SensorModel::kSickLms200_361) (361 / 180 deg).
    */
  RangeSensor sensor = RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx_181, 0.01);
  /** \brief Families to draw from, round-robin by pair index; non-empty. Default: all five. */
  std::vector<SceneFamily> families = allSceneFamilies();
  /** \brief Seed of the whole set; any value. Default 1. */
  std::uint64_t seed = 1;
  /** \brief Largest robot translation between the scans [m]; >= 0, default 0.35. */
  double max_translation = 0.35;
  /** \brief Largest robot rotation between the scans [rad]; in [0, pi/2], default 10 deg. */
  double max_rotation = 10.0 * M_PI / 180.0;
  /** \brief Walkers per corridor, office and junction scene; 0 <= people_min <= people_max <= 20.
    * Default 1-3. */
  int people_min = 1;
  int people_max = 3;
  /** \brief Walkers per hall scene (the crowd); 0 <= crowd_min <= crowd_max <= 20. Default 3-6. */
  int crowd_min = 3;
  int crowd_max = 6;
  /** \brief Distance a walker moves between the scans [m]; 0 <= step_min <= step_max <= 3. Default 0.3-1. */
  double step_min = 0.3;
  double step_max = 1.0;
  /** \brief Distance of every walker from the sensor at both scans [m]; 0.3 <= min < max <= sensor.range_max.
    * Default 0.5-3.5 (Lee et al. 2013, Appendix A: d between M/2 + R/2 + e and D - R/2, e = 0.5 m, D = 3.5 m). */
  double people_range_min = 0.5;
  double people_range_max = 3.5;

  /** \brief Throws std::invalid_argument naming the first field out of its range. */
  void validate() const;
};

/** \brief Builds scan pairs; pair i depends only on (config, i), so any subset can be made in any order.
  *
  * Deterministic: only std::mt19937 seeded through std::seed_seq and the explicit distributions of
  * portable_random.h are used (the scan geometry uses libm's sin/cos/sqrt, identical on one platform).
  */
class PairGenerator {
 public:
  using Ptr = std::shared_ptr<PairGenerator>;
  using ConstPtr = std::shared_ptr<const PairGenerator>;

  /** \brief Validates the config (throws std::invalid_argument). */
  explicit PairGenerator(const PairGeneratorConfig& config);

  /** \brief Pair number `index` of the set. */
  ScanPair generate(std::size_t index) const;

  const PairGeneratorConfig& getConfig() const { return config_; }

 private:
  PairGeneratorConfig config_;
};

/** \brief Pairs 0 .. n-1 of the set described by `config`. */
std::vector<ScanPair> generatePairs(const PairGeneratorConfig& config, std::size_t n);

}  // namespace simulation
}  // namespace polarscan
