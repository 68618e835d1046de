// `import polarscan`: the Python bindings (pybind11). Each file binds one part of the library.
#include <pybind11/pybind11.h>

#include "evaluation.h"
#include "keyword_parameters.h"
#include "matching.h"
#include "readers.h"
#include "restoration.h"
#include "scan.h"
#include "slam.h"

#include <polarscan/common/scan_geometry.h>
#include <polarscan/io/format_error.h>

namespace py = pybind11;

namespace {

/** Imports NumPy, which the arrays need. Without it the import fails with what is missing and how to fix it,
  * not pybind11's bare "initialization failed" (an ImportError from any std::exception thrown here). */
void requireNumpy() {
  try {
    py::module_::import("numpy");
  } catch (const py::error_already_set& e) {
    const py::module_ sys = py::module_::import("sys");
    const std::string executable = py::str(sys.attr("executable"));
    const std::string version = py::str(sys.attr("version"));
    throw py::import_error(
        "polarscan needs NumPy: import numpy failed (" + std::string(py::str(e.type().attr("__name__"))) + ": " +
        std::string(py::str(e.value())) + "). This is " + executable + " (Python " + version.substr(0, version.find(' ')) +
        "); polarscan was built for " POLARSCAN_PYTHON_EXECUTABLE " (Python " POLARSCAN_PYTHON_VERSION ", NumPy "
        POLARSCAN_NUMPY_VERSION "). Either install NumPy for this interpreter (" + executable + " -m pip install numpy; "
        "Debian: apt-get install python3-numpy), or run " POLARSCAN_PYTHON_EXECUTABLE ", or build polarscan for this "
        "interpreter: cmake -S . -B build -DPython3_EXECUTABLE=" + executable + " (or pip install . with it; "
        "docs/python.md).");
  }
}

}  // namespace

PYBIND11_MODULE(polarscan, m) {
  requireNumpy();
  m.doc() = "polarscan: robust 2D laser scan matching in dynamic environments (Polar Scan Matching with the scan\n"
            "restoration of Lee, Lee & Lee 2013). Scans in, poses out; see help(polarscan.PolarScanMatcher), and for\n"
            "odometry and SLAM with occupancy grid maps help(polarscan.Slam).";
  // FormatError (a file that cannot be read) derives from ScanModelError, in Python as in C++.
  const auto& scan_model_error = py::register_exception<polarscan::ScanModelError>(m, "ScanModelError", PyExc_ValueError);
  py::register_exception<polarscan::io::FormatError>(m, "FormatError", scan_model_error.ptr());
  polarscan::python::bindParameterTable(m);
  polarscan::python::bindScan(m);
  polarscan::python::bindMatching(m);
  polarscan::python::bindRestoration(m);
  polarscan::python::bindReaders(m);
  polarscan::python::bindEvaluation(m);
  polarscan::python::bindSlam(m);
}
