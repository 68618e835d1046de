#pragma once

#include <memory>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/evaluation/method_runner.h>
#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace python {

/** \brief The Python `polarscan.Scan`: a scan cloud in the beam layout (one point per beam in bearing order,
  * NaN for no return; common/scan_cloud.h) and its bearing grid. The cloud is what the C++ matchers and the
  * CLI see, so results from Python and from `polarscan match` are the same bit for bit. */
struct Scan {
  std::shared_ptr<evaluation::ScanCloud> cloud = std::make_shared<evaluation::ScanCloud>();
  ScanGeometry geometry;
  /** \brief The ranges as measured, for a scan made from ranges (a LaserScan: Scan(ranges, ...), read_carmen,
    * read_bag, simulate): what SLAM takes, as `polarscan slam` takes a log's (ranges recomputed from the
    * cloud's float points can differ in the last bit). Empty for scans from points or PCD files. */
  std::shared_ptr<const PolarScan> measured;
};

/** \brief The scan of a LaserScan (no-return readings become NaN points), as `polarscan convert` writes it. */
Scan scanFromLaserScan(const io::LaserScan& laser);

/** \brief The scan as SLAM takes it: the measured ranges, else the ranges of the points. */
PolarScan polarScanOf(const Scan& scan);

/** \brief A pose argument (x [m], y [m], theta [rad]) from any sequence of three numbers.
  * \throws ValueError naming `name` otherwise. */
Eigen::Vector3d poseArgument(const pybind11::object& pose, const char* name);

/** \brief Registers Scan, read_pcd and write_pcd. */
void bindScan(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
