// polarscan.read_carmen, read_bag and read_pcds: iterators over the scans of CARMEN logs, ROS 1 bags and
// directories of PCD files.
#include "readers.h"

#include <algorithm>
#include <filesystem>

#include <pybind11/stl.h>

#include <polarscan/io/carmen_log.h>
#include <polarscan/io/format_error.h>
#include <polarscan/io/scan_pcd.h>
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

/** The *.pcd files of a directory in name order, read one at a time. */
class PcdReader {
 public:
  explicit PcdReader(const std::string& dir) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
      if (entry.is_regular_file() && entry.path().extension() == ".pcd") paths_.push_back(entry.path().string());
    if (error) throw io::FormatError(dir, 0, "cannot list the directory: " + error.message());
    std::sort(paths_.begin(), paths_.end());
  }
  py::tuple next() {
    if (next_ == paths_.size()) throw py::stop_iteration();
    const std::string& path = paths_[next_++];
    Scan scan;
    scan.geometry = io::loadScanPCD(path, *scan.cloud);
    return py::make_tuple(path, scan);
  }
  std::size_t size() const { return paths_.size(); }

 private:
  std::vector<std::string> paths_;
  std::size_t next_ = 0;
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

  py::class_<PcdReader>(m, "PcdReader")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &PcdReader::next)
      .def("__len__", &PcdReader::size);
  m.def("read_pcds", [](const std::string& dir) { return new PcdReader(dir); }, py::arg("dir"),
        "Iterates over the *.pcd files of a directory in name order, as read_pcd reads them: yields (path, Scan).");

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
