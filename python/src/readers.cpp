// polarscan.read_carmen and read_bag: iterators over the scans of CARMEN logs and ROS 1 bags.
#include "readers.h"

#include <pybind11/stl.h>

#include <polarscan/io/carmen_log.h>
#ifdef POLARSCAN_WITH_ROSBAG
#include <polarscan/io/rosbag_scans.h>
#endif

#include "scan.h"

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

py::tuple poseTuple(const io::Pose2D& p) { return py::make_tuple(p.x, p.y, p.theta); }

/** One CARMEN message: its keyword, line, timestamps, poses and (for laser messages) the scan. */
struct CarmenMessage {
  io::CarmenRecord record;
};

class CarmenReader {
 public:
  explicit CarmenReader(const std::string& path) : reader_(path) {}
  CarmenMessage next() {
    CarmenMessage message;
    if (!reader_.next(message.record)) throw py::stop_iteration();
    return message;
  }

 private:
  io::CarmenLogReader reader_;
};

#ifdef POLARSCAN_WITH_ROSBAG
class BagReader {
 public:
  BagReader(const std::string& path, const std::string& topic) : reader_(path, topic) {}
  py::tuple next() {
    io::LaserScan laser;
    if (!reader_.next(laser)) throw py::stop_iteration();
    return py::make_tuple(laser.timestamp, scanFromLaserScan(laser));
  }
  std::size_t size() const { return reader_.size(); }

 private:
  io::RosbagScanReader reader_;
};
#endif

}  // namespace

void bindReaders(py::module_& m) {
  py::class_<CarmenMessage>(m, "CarmenMessage", "One message of a CARMEN log (FLASER, ROBOTLASER1, ODOM, LASER_READING).")
      .def_property_readonly("type", [](const CarmenMessage& c) { return std::string(io::toString(c.record.type)); })
      .def_property_readonly("line", [](const CarmenMessage& c) { return c.record.line; }, "1-based line in the file")
      .def_property_readonly("timestamp", [](const CarmenMessage& c) { return c.record.timestamp; }, "ipc time [s]")
      .def_property_readonly("odom", [](const CarmenMessage& c) { return poseTuple(c.record.odom); },
                             "(x [m], y [m], theta [rad]) of the robot from odometry")
      .def_property_readonly("laser", [](const CarmenMessage& c) { return poseTuple(c.record.laser); },
                             "(x, y, theta) of the laser (GMapping-corrected logs: the corrected pose)")
      .def_property_readonly("scan", [](const CarmenMessage& c) -> py::object {
        if (!c.record.hasScan()) return py::none();
        return py::cast(scanFromLaserScan(c.record.scan));
      }, "the Scan, or None for ODOM");

  py::class_<CarmenReader>(m, "CarmenReader")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &CarmenReader::next);
  m.def("read_carmen", [](const std::string& path) { return new CarmenReader(path); }, py::arg("path"),
        "Iterates over the messages of a CARMEN log (plain or gzip), one line at a time: for m in read_carmen(p): "
        "m.scan, m.odom. Raises RuntimeError naming the file and line of a malformed message.");

#ifdef POLARSCAN_WITH_ROSBAG
  py::class_<BagReader>(m, "BagReader")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &BagReader::next)
      .def("__len__", &BagReader::size);
  m.def("read_bag", [](const std::string& path, const std::string& topic) { return new BagReader(path, topic); },
        py::arg("path"), py::arg("topic"),
        "Iterates over the sensor_msgs/LaserScan messages of `topic` in a ROS 1 bag: yields (stamp [s], Scan).");
#endif
}

}  // namespace python
}  // namespace polarscan
