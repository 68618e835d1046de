// `import polarscan`: the Python bindings (pybind11). Each file binds one part of the library.
#include <pybind11/pybind11.h>

#include "evaluation.h"
#include "keyword_parameters.h"
#include "matching.h"
#include "readers.h"
#include "restoration.h"
#include "scan.h"

#include <polarscan/common/scan_geometry.h>
#include <polarscan/io/format_error.h>

namespace py = pybind11;

PYBIND11_MODULE(polarscan, m) {
  m.doc() = "polarscan: robust 2D laser scan matching in dynamic environments (Polar Scan Matching with the scan\n"
            "restoration of Lee, Lee & Lee 2013). Scans in, poses out; see help(polarscan.PolarScanMatcher).";
  // FormatError (a file that cannot be read) derives from ScanModelError, in Python as in C++.
  const auto& scan_model_error = py::register_exception<polarscan::ScanModelError>(m, "ScanModelError", PyExc_ValueError);
  py::register_exception<polarscan::io::FormatError>(m, "FormatError", scan_model_error.ptr());
  polarscan::python::bindParameterTable(m);
  polarscan::python::bindScan(m);
  polarscan::python::bindMatching(m);
  polarscan::python::bindRestoration(m);
  polarscan::python::bindReaders(m);
  polarscan::python::bindEvaluation(m);
}
