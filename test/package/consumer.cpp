// The README's example, compiled against an installed polarscan: restore two scans, match them with PSM
// through pcl::Registration::Ptr exactly where pcl::IterativeClosestPoint would go.
#include <iostream>

#include <pcl/point_types.h>
#include <polarscan/common/scan_cloud.h>
#include <polarscan/filters/scan_restoration.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/robust_scan_matching.h>
#include <polarscan/simulation/ray_caster.h>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

int main() {
  // Two scans of a room, the second taken 0.2 m forward, 5 deg to the left.
  polarscan::simulation::Scene room;
  room.walls = {{{-3, -2}, {5, -2}}, {{5, -2}, {5, 3}}, {{5, 3}, {-3, 3}}, {{-3, 3}, {-3, -2}}};
  const polarscan::simulation::RangeSensor sensor;
  Cloud::Ptr reference(new Cloud), current(new Cloud);
  polarscan::fromPolarScan(polarscan::simulation::castScan(room, {0, 0, 0}, sensor), *reference);
  polarscan::fromPolarScan(polarscan::simulation::castScan(room, {0.2, 0, 0.0873}, sensor), *current);

  // --- the README example starts here ---
  pcl::Filter<pcl::PointXYZ>::Ptr restore(new polarscan::ScanRestoration<pcl::PointXYZ>);
  Cloud::Ptr ref_restored(new Cloud), cur_restored(new Cloud);
  restore->setInputCloud(reference);
  restore->filter(*ref_restored);
  restore->setInputCloud(current);
  restore->filter(*cur_restored);

  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr psm(new polarscan::PolarScanMatching<pcl::PointXYZ, pcl::PointXYZ>);
  psm->setInputTarget(ref_restored);  // reference scan
  psm->setInputSource(cur_restored);  // current scan
  Cloud aligned;
  psm->align(aligned);
  std::cout << "converged " << psm->hasConverged() << "\n" << psm->getFinalTransformation() << "\n";
  // --- the README example ends here ---

  // --- the README's robust example starts here ---
  pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>::Ptr robust(
      new polarscan::RobustScanMatching<pcl::PointXYZ, pcl::PointXYZ>);  // PSM inside; setMatcher(icp) for ICP
  robust->setInputTarget(reference);  // raw scans: it finds what moved between them
  robust->setInputSource(current);
  robust->align(aligned);
  // --- the README's robust example ends here ---

  const Eigen::Matrix4f t = psm->getFinalTransformation(), r = robust->getFinalTransformation();
  const bool ok = psm->hasConverged() && std::abs(t(0, 3) - 0.2f) < 0.01f && std::abs(t(1, 3)) < 0.01f &&
                  robust->hasConverged() && std::abs(r(0, 3) - 0.2f) < 0.01f && std::abs(r(1, 3)) < 0.01f;
  return ok ? 0 : 1;
}
