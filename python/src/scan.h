#pragma once

#include <memory>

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
};

/** \brief The scan of a LaserScan (no-return readings become NaN points), as `polarscan convert` writes it. */
Scan scanFromLaserScan(const io::LaserScan& laser);

/** \brief Registers Scan, read_pcd and write_pcd. */
void bindScan(pybind11::module_& m);

}  // namespace python
}  // namespace polarscan
