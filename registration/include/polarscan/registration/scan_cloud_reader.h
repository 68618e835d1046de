#pragma once

#include <pcl/point_cloud.h>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/registration/polar_projection.h>

namespace polarscan {

/** \brief Turns a stream of scan clouds into PolarScans, remembering the grid between calls.
  *
  * A cloud with one point per beam of the remembered (or explicit) grid, every finite point on its beam,
  * is read directly (one hypot per point). Anything else goes through the scan model of
  * common/scan_cloud.h (inferScanGeometry, toPolarScan), which also recovers clouds that dropped their
  * invalid beams and rejects inconsistent ones.
  */
template <typename PointT>
class ScanCloudReader {
 public:
  /** \brief Reads `cloud` on `geometry`, or on its inferred grid when geometry.beam_count == 0.
    * \throws ScanModelError when the cloud does not fit the scan model; its message starts with "`what`: "
    *         when `what` is given (e.g. "target cloud").
    */
  void read(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, PolarScan& out,
            const char* what = nullptr);

 private:
  void readUnnamed(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, PolarScan& out);
  /** \brief The direct path; false when the cloud is not one point per beam of `geometry`. */
  bool readOnGrid(const pcl::PointCloud<PointT>& cloud, const ScanGeometry& geometry, PolarScan& out);

  ScanGeometry inferred_;
  BeamTable beams_;
};

}  // namespace polarscan

#include <polarscan/registration/impl/scan_cloud_reader.hpp>
