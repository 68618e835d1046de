#pragma once
// A scan pair as the benchmarked matchers take it: the beam layout with NaN (PSM, the robust pipeline) and
// the NaN-free clouds (PCL's ICP, whose asserts abort on NaN).

#include <vector>

#include <benchmark/benchmark.h>
#include <pcl/filters/filter.h>
#include <pcl/point_types.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/simulation/pair_generator.h>

namespace polarscan {
namespace bench {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct PairClouds {
  Cloud::Ptr target, source;              ///< one point per beam, NaN for no return
  Cloud::Ptr dense_target, dense_source;  ///< NaN removed
};

inline PairClouds pairClouds(const PolarScan& reference, const PolarScan& current) {
  PairClouds p{Cloud::Ptr(new Cloud), Cloud::Ptr(new Cloud), Cloud::Ptr(new Cloud), Cloud::Ptr(new Cloud)};
  fromPolarScan(reference, *p.target);
  fromPolarScan(current, *p.source);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(*p.target, *p.dense_target, kept);
  pcl::removeNaNFromPointCloud(*p.source, *p.dense_source, kept);
  return p;
}

/** \brief The first `count` dynamic pairs (corridor, office, hall, junction; walkers and doors) of
  * `polarscan simulate --seed 1` at 181 beams over 180 deg or, for any other `beams`, 1081 over 270 deg. */
inline std::vector<PairClouds> simulatedDynamicPairs(int beams, std::size_t count) {
  simulation::PairGeneratorConfig config;
  if (beams != 181) config.sensor = simulation::RangeSensor::fromModel(SensorModel::kHokuyoUtm30lx, 0.01);
  config.families = {simulation::SceneFamily::kCorridor, simulation::SceneFamily::kOffice, simulation::SceneFamily::kHall,
                     simulation::SceneFamily::kJunction};
  const simulation::PairGenerator generator(config);
  std::vector<PairClouds> pairs;
  for (std::size_t i = 0; i < count; ++i) {
    const simulation::ScanPair sp = generator.generate(i);
    pairs.push_back(pairClouds(sp.reference, sp.current));
  }
  return pairs;
}

/** \brief One match per benchmark iteration, the pairs in turn, on the NaN-free clouds (PCL's ICP). */
template <typename Registration>
void alignDenseInTurn(benchmark::State& state, Registration& registration, const std::vector<PairClouds>& pairs) {
  Cloud aligned;
  std::size_t k = 0;
  for (auto _ : state) {
    const PairClouds& p = pairs[k++ % pairs.size()];
    registration.setInputTarget(p.dense_target);
    registration.setInputSource(p.dense_source);
    registration.align(aligned);
    benchmark::DoNotOptimize(aligned.data());
  }
}

}  // namespace bench
}  // namespace polarscan
