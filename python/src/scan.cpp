// polarscan.Scan, read_pcd, write_pcd.
#include "scan.h"

#include <cmath>

#include <polarscan/common/scan_cloud.h>
#include <polarscan/io/scan_pcd.h>

namespace py = pybind11;

namespace polarscan {
namespace python {

Scan scanFromLaserScan(const io::LaserScan& laser) {
  Scan scan;
  io::toPointCloud(laser, *scan.cloud);
  scan.geometry = laser.geometry();
  scan.measured = std::make_shared<const PolarScan>(io::toPolarScan(laser));
  return scan;
}

PolarScan polarScanOf(const Scan& scan) { return scan.measured ? *scan.measured : toPolarScan(*scan.cloud, scan.geometry); }

Eigen::Vector3d poseArgument(const py::object& pose, const char* name) {
  if (!py::isinstance<py::sequence>(pose) || py::isinstance<py::str>(pose) || py::len(pose) != 3)
    throw py::value_error(std::string(name) + ": expected (x, y, theta) [m, m, rad]");
  const py::sequence values = pose;
  return {values[0].cast<double>(), values[1].cast<double>(), values[2].cast<double>()};
}

namespace {

Scan fromRanges(const py::array_t<double, py::array::c_style | py::array::forcecast>& ranges, double angle_min,
                double angle_increment) {
  if (ranges.ndim() != 1) throw py::value_error("ranges: expected a 1-D array, got " + std::to_string(ranges.ndim()) + "-D");
  io::LaserScan laser;
  laser.angle_min = angle_min;
  laser.angle_increment = angle_increment;
  laser.ranges.assign(ranges.data(), ranges.data() + ranges.size());
  laser.geometry().validate();
  return scanFromLaserScan(laser);
}

Scan fromPoints(const py::array_t<double, py::array::c_style | py::array::forcecast>& points, py::object angle_min,
                py::object angle_increment, py::object beam_count) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw py::value_error("points: expected an (N, 2) or (N, 3) array of x, y [m] in the sensor frame");
  if (angle_min.is_none() != angle_increment.is_none())
    throw py::value_error("give both angle_min and angle_increment, or neither (the grid is then inferred)");
  Scan scan;
  const auto p = points.unchecked<2>();
  scan.cloud->resize(static_cast<std::size_t>(points.shape(0)));
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    auto& q = (*scan.cloud)[static_cast<std::size_t>(i)];
    q.x = static_cast<float>(p(i, 0));
    q.y = static_cast<float>(p(i, 1));
    q.z = std::isfinite(q.x) && std::isfinite(q.y) ? 0.0f : std::nanf("");
  }
  scan.cloud->width = static_cast<std::uint32_t>(scan.cloud->size());
  scan.cloud->height = 1;
  scan.cloud->is_dense = false;
  if (angle_min.is_none()) {
    scan.geometry = inferScanGeometry(*scan.cloud);
  } else {
    scan.geometry.angle_min = angle_min.cast<double>();
    scan.geometry.angle_increment = angle_increment.cast<double>();
    scan.geometry.beam_count = beam_count.is_none() ? scan.cloud->size() : beam_count.cast<std::size_t>();
    scan.geometry.validate();
  }
  if (scan.cloud->size() != scan.geometry.beam_count)  // dropped beams: back onto the grid
    return scanFromLaserScan(io::toLaserScan(*scan.cloud, scan.geometry));
  toPolarScan(*scan.cloud, scan.geometry);  // checks the points against the grid
  return scan;
}

/** The (N, 2) x, y of the cloud as a read-only view (no copy; pcl::PointXYZ is 16 bytes, x and y first). */
py::array pointsView(const Scan& scan, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(scan.cloud->size());
  py::array view(py::dtype::of<float>(), {n, py::ssize_t(2)},
                 {static_cast<py::ssize_t>(sizeof(pcl::PointXYZ)), static_cast<py::ssize_t>(sizeof(float))},
                 n > 0 ? &scan.cloud->points[0].x : nullptr, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

py::array_t<float> rangesOf(const Scan& scan) {
  py::array_t<float> out(static_cast<py::ssize_t>(scan.cloud->size()));
  auto r = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < scan.cloud->size(); ++i) {
    const auto& p = (*scan.cloud)[i];
    r(static_cast<py::ssize_t>(i)) = std::isfinite(p.x) && std::isfinite(p.y) ? std::hypot(p.x, p.y) : std::nanf("");
  }
  return out;
}

}  // namespace

void bindScan(py::module_& m) {
  py::class_<Scan>(m, "Scan",
                   "A 2D laser scan: one point per beam in bearing order (x, y in the sensor frame [m]), NaN where the\n"
                   "beam saw nothing, on the grid bearing_i = angle_min + i * angle_increment [rad].\n\n"
                   "Scan(ranges, angle_min, angle_increment): from ranges [m] (NaN or inf: no return).\n"
                   "Scan.from_points(points, angle_min=None, angle_increment=None, beam_count=None): from an (N, 2) array.")
      .def(py::init(&fromRanges), py::arg("ranges"), py::arg("angle_min"), py::arg("angle_increment"))
      .def_static("from_points", &fromPoints, py::arg("points"), py::arg("angle_min") = py::none(),
                  py::arg("angle_increment") = py::none(), py::arg("beam_count") = py::none(),
                  "A scan from an (N, 2) array of x, y [m] (NaN rows: no return) on the grid angle_min, angle_increment\n"
                  "[rad] with beam_count beams (default N). Without a grid it is inferred from the bearings (one point\n"
                  "per beam, or dropped beams on a regular grid). Dropped beams are put back on their bearings.")
      .def_property_readonly("points", [](py::object self) { return pointsView(self.cast<const Scan&>(), self); },
                             "(N, 2) float32 x, y [m], NaN for no return: a read-only view of the scan, no copy")
      .def_property_readonly("ranges", &rangesOf, "(N,) float32 ranges [m], NaN for no return (computed: a copy)")
      .def_property_readonly("angle_min", [](const Scan& s) { return s.geometry.angle_min; }, "bearing of beam 0 [rad]")
      .def_property_readonly("angle_increment", [](const Scan& s) { return s.geometry.angle_increment; },
                             "angle between beams [rad]")
      .def_property_readonly("beam_count", [](const Scan& s) { return s.geometry.beam_count; })
      .def_property_readonly("valid_count", [](const Scan& s) {
        std::size_t n = 0;
        for (const auto& p : *s.cloud) n += std::isfinite(p.x) && std::isfinite(p.y);
        return n;
      }, "number of beams with a return")
      .def("__len__", [](const Scan& s) { return s.geometry.beam_count; })
      .def("__repr__", [](const Scan& s) {
        return "<polarscan.Scan " + std::to_string(s.geometry.beam_count) + " beams, angle_min " +
               std::to_string(s.geometry.angle_min) + " rad, increment " + std::to_string(s.geometry.angle_increment) +
               " rad>";
      });

  m.def("read_pcd", [](const std::string& path) {
    Scan scan;
    scan.geometry = io::loadScanPCD(path, *scan.cloud);
    return scan;
  }, py::arg("path"), "Reads a scan PCD file (as `polarscan match` does). Raises RuntimeError naming the file and line.");
  m.def("write_pcd", [](const std::string& path, const Scan& scan, bool binary) {
    io::saveScanPCD(path, *scan.cloud, scan.geometry, binary);
  }, py::arg("path"), py::arg("scan"), py::arg("binary") = false,
        "Writes a scan PCD file with its grid in the header (ASCII, or PCL's binary format).");
}

}  // namespace python
}  // namespace polarscan
