// polarscan.restore: ScanRestoration (Lee, Lee & Lee 2013, Section 3) of one scan, with its diagnostics.
#include "restoration.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <polarscan/filters/scan_restoration.h>

#include "keyword_parameters.h"
#include "scan.h"

namespace py = pybind11;

namespace polarscan {
namespace python {

namespace {

const std::vector<std::string> kRestoration{"restoration"};

template <typename T>
py::array_t<T> toArray(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::tuple restore(const Scan& scan, const py::kwargs& kw) {
  const evaluation::MatcherConfig config = configFromKeywords(kw, kRestoration);
  ScanRestoration<pcl::PointXYZ> filter;
  filter.setParameters(config.restoration);
  filter.setScanGeometry(scan.geometry);
  try {
    filter.getParameters().validate(scan.geometry.angle_increment);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  Scan out;
  out.geometry = scan.geometry;
  {
    py::gil_scoped_release release;
    filter.setInputCloud(scan.cloud);
    filter.filter(*out.cloud);
  }
  return py::make_tuple(out, filter.getDiagnostics());
}

}  // namespace

void bindRestoration(py::module_& m) {
  py::class_<RestorationDiagnostics>(m, "RestorationDiagnostics",
                                     "What the restoration found: segments, targets (Eqs. 13-14) and restored runs.")
      .def_property_readonly("segments", [](const RestorationDiagnostics& d) {
        py::list out;
        for (const auto& s : d.segmentation.segments) out.append(py::make_tuple(s.first, s.last));
        return out;
      }, "[(first, last)] beam index ranges of the segments (Section 3.1)")
      .def_property_readonly("breakpoints", [](const RestorationDiagnostics& d) { return toArray(d.segmentation.breakpoint); },
                             "per beam: 1 for a breakpoint")
      .def_property_readonly("targets", [](const RestorationDiagnostics& d) {
        py::list out;
        for (const auto& t : d.targets) out.append(py::make_tuple(t.first, t.last, toString(t.reason)));
        return out;
      }, "[(first, last, reason)] restoration targets; reason 'size' (Eq. 13), 'gradient' (Eq. 14) or 'moved'")
      .def_property_readonly("runs", [](const RestorationDiagnostics& d) {
        py::list out;
        for (const auto& r : d.runs)
          out.append(py::make_tuple(r.first, r.last, toString(r.outcome),
                                    r.outcome == RunOutcome::kRestored ? toString(r.restoration.used) : ""));
        return out;
      }, "[(first, last, outcome, interpolation used)] runs of target beams and what happened to them")
      .def_property_readonly("restored", [](const RestorationDiagnostics& d) { return toArray(d.restored); },
                             "per beam: 1 where the output point is a restored one")
      .def_readonly("note", &RestorationDiagnostics::note, "why the scan was passed through unchanged, or ''");

  m.def("restore", &restore, py::arg("scan"),
        ("restore(scan, **params) -> (restored Scan, RestorationDiagnostics): replaces what moving obstacles hid\n"
         "(small segments, Eq. 13; gradient-bounded runs, Eq. 14) by the static surface around it.\n\n" +
         parameterDocs(kRestoration)).c_str());
}

}  // namespace python
}  // namespace polarscan
