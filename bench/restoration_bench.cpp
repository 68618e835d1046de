// Scan restoration per scan on ray-cast dynamic scans at 181 and 1081 beams, beside PSM and PCL ICP on
// the same scans (the paper: restoration takes 1.7-6.5% of PSM's time; target <= 5%, <= 5 us at 181).
#include <benchmark/benchmark.h>

#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restoration.h>
#include <polarscan/filters/target_size_bounds.h>
#include <polarscan/registration/polar_scan_matcher.h>
#include <polarscan/simulation/ray_caster.h>

namespace {

using namespace polarscan;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

SensorModel modelFor(int beams) { return beams == 181 ? SensorModel::kSickLms200_181 : SensorModel::kHokuyoUtm30lx; }

/** An office room with a pillar and three people, who move between the two scans. */
simulation::Scene officeScene(bool later) {
  simulation::Scene scene;
  const Eigen::Vector2d c[4] = {{-4.0, -3.0}, {6.0, -3.0}, {6.0, 4.0}, {-4.0, 4.0}};
  for (int k = 0; k < 4; ++k) scene.walls.push_back({c[k], c[(k + 1) % 4]});
  scene.walls.push_back({{2.5, 4.0}, {2.5, 2.5}});
  scene.discs.push_back({{3.5, -1.8}, 0.25});
  const double people[3][3] = {{1.0, 0.1, 0.3}, {1.6, -0.6, 0.2}, {2.4, 0.7, 0.25}};  // distance, bearing, spread
  for (const auto& p : people) {
    const double b = p[1] + (later ? 0.06 : 0.0);
    const Eigen::Vector2d centre = p[0] * Eigen::Vector2d(std::cos(b), std::sin(b));
    const Eigen::Vector2d across(-std::sin(b), std::cos(b));
    scene.discs.push_back({centre + 0.5 * p[2] * across, 0.065});
    scene.discs.push_back({centre - 0.5 * p[2] * across, 0.065});
  }
  return scene;
}

struct ScanPair {
  PolarScan reference;
  PolarScan current;
  simulation::Pose2 truth;
};

ScanPair makePair(int beams) {
  const simulation::RangeSensor sensor = simulation::RangeSensor::fromModel(modelFor(beams), 0.005);
  std::mt19937 rng(11);
  simulation::Pose2 current_pose;
  current_pose.x = 0.1;
  current_pose.y = 0.05;
  current_pose.theta = 0.035;
  ScanPair pair;
  pair.reference = simulation::castScan(officeScene(false), simulation::Pose2{}, sensor, &rng);
  pair.current = simulation::castScan(officeScene(true), current_pose, sensor, &rng);
  pair.truth = current_pose;
  return pair;
}

/** The paper's parameters at 181 beams; Appendix A for 0.13 m legs within 3.5 m at 1081 beams. */
RestorationParameters parametersFor(int beams) {
  RestorationParameters p;
  if (beams != 181) {
    const SensorSpec spec = sensorSpec(modelFor(beams));
    ObstacleScenario scenario;
    scenario.obstacle_diameter = 0.13;
    scenario.beam_count = spec.geometry.beam_count;
    scenario.resolution = spec.geometry.angle_increment;
    const TargetSizeBounds b = computeTargetSizeBounds(scenario);
    p.targets.c1 = b.c1;
    p.targets.c2 = b.c2;
  }
  return p;
}

void BM_ScanRestorer(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const ScanPair pair = makePair(beams);
  ScanRestorer restorer(parametersFor(beams));
  restorer.restore(pair.current);  // size the buffers
  for (auto _ : state) benchmark::DoNotOptimize(restorer.restore(pair.current).data());
  state.counters["runs"] = static_cast<double>(restorer.getDiagnostics().runs.size());
}
BENCHMARK(BM_ScanRestorer)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond);

void BM_ScanRestorationFilter(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const ScanPair pair = makePair(beams);
  Cloud::Ptr cloud(new Cloud);
  fromPolarScan(pair.current, *cloud);
  ScanRestoration<pcl::PointXYZ> filter;
  filter.setParameters(parametersFor(beams));
  filter.setScanGeometry(pair.current.geometry);
  filter.setInputCloud(cloud);
  Cloud out;
  for (auto _ : state) {
    filter.filter(out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ScanRestorationFilter)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond);

void BM_PolarScanMatcher(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const ScanPair pair = makePair(beams);
  PolarScanMatcher psm;
  psm.setConfig(resolvePsmConfig(PsmConfig(), pair.reference.geometry, modelFor(beams)));
  psm.setReference(pair.reference);
  PsmResult result = psm.match(pair.current, Eigen::Vector3d::Zero());
  for (auto _ : state) {
    result = psm.match(pair.current, Eigen::Vector3d::Zero());
    benchmark::DoNotOptimize(result.pose.data());
  }
  state.counters["converged"] = result.converged ? 1.0 : 0.0;
  state.counters["err_cm"] = 100.0 * std::hypot(result.pose.x() - pair.truth.x, result.pose.y() - pair.truth.y);
}
BENCHMARK(BM_PolarScanMatcher)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond);

void BM_IcpPcl(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const ScanPair pair = makePair(beams);
  Cloud::Ptr source(new Cloud), target(new Cloud), raw(new Cloud);
  pcl::Indices kept;
  fromPolarScan(pair.current, *raw);
  pcl::removeNaNFromPointCloud(*raw, *source, kept);
  fromPolarScan(pair.reference, *raw);
  pcl::removeNaNFromPointCloud(*raw, *target, kept);
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputTarget(target);
  icp.setMaxCorrespondenceDistance(0.5);
  icp.setMaximumIterations(50);
  Cloud aligned;
  for (auto _ : state) {
    icp.setInputSource(source);
    icp.align(aligned);
    benchmark::DoNotOptimize(aligned.data());
  }
}
BENCHMARK(BM_IcpPcl)->Arg(181)->Arg(1081)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
