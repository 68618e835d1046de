#include <polarscan/common/scan_cloud.h>

#include <pcl/point_types.h>

#include <algorithm>

namespace polarscan {
namespace detail {

void requireEnoughPoints(std::size_t valid, std::size_t required) {
  if (valid < required)
    throw ScanModelError("scan has " + std::to_string(valid) + " valid points, at least " + std::to_string(required) +
                         " are needed");
}

void requireMonotonic(const CloudBearings& b) {
  for (std::size_t k = 1; k < b.bearing.size(); ++k)
    if (!(b.bearing[k] > b.bearing[k - 1]))
      throw ScanModelError("bearings are not monotonic: point " + std::to_string(b.index[k]) + " (" +
                           std::to_string(b.bearing[k] * 180.0 / M_PI) + " deg) does not follow point " +
                           std::to_string(b.index[k - 1]) + " (" + std::to_string(b.bearing[k - 1] * 180.0 / M_PI) +
                           " deg) counter-clockwise");
}

ScanGeometry fitGrid(const std::vector<double>& beam, const std::vector<double>& bearing, std::size_t beam_count,
                     double tolerance) {
  // Least-squares line bearing = angle_min + beam * increment.
  const double n = static_cast<double>(beam.size());
  double sb = 0, sa = 0, sbb = 0, sba = 0;
  for (std::size_t k = 0; k < beam.size(); ++k) {
    sb += beam[k];
    sa += bearing[k];
    sbb += beam[k] * beam[k];
    sba += beam[k] * bearing[k];
  }
  const double denom = n * sbb - sb * sb;
  if (denom <= 0.0) throw ScanModelError("scan has too few distinct beams to infer its bearing grid");
  ScanGeometry g;
  g.angle_increment = (n * sba - sb * sa) / denom;
  g.angle_min = (sa - g.angle_increment * sb) / n;
  g.beam_count = beam_count;
  if (!(g.angle_increment > 0.0)) throw ScanModelError("bearings do not increase with the beam index");
  for (std::size_t k = 0; k < beam.size(); ++k) {
    const double off = (bearing[k] - g.bearing(static_cast<std::size_t>(beam[k]))) / g.angle_increment;
    if (std::abs(off) > tolerance)
      throw ScanModelError("bearings are not on a regular grid: beam " + std::to_string(static_cast<long>(beam[k])) +
                           " is " + std::to_string(off) + " increments off the fitted grid");
  }
  g.validate();
  return g;
}

ScanGeometry inferGrid(const CloudBearings& b, std::size_t cloud_size, double tolerance) {
  std::vector<double> beam(b.bearing.size());
  if (b.has_placeholders) {  // one point per beam: the cloud position is the beam index
    for (std::size_t k = 0; k < beam.size(); ++k) beam[k] = static_cast<double>(b.index[k]);
    return fitGrid(beam, b.bearing, cloud_size, tolerance);
  }
  // Dense cloud: the smallest bearing step is one beam, every other step a whole multiple of it.
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < b.bearing.size(); ++k) step = std::min(step, b.bearing[k] - b.bearing[k - 1]);
  beam[0] = 0.0;
  for (std::size_t k = 1; k < b.bearing.size(); ++k) {
    const double q = (b.bearing[k] - b.bearing[k - 1]) / step;
    const double whole = std::round(q);
    if (std::abs(q - whole) > tolerance)
      throw ScanModelError("bearings are not on a regular grid: the step before point " + std::to_string(b.index[k]) +
                           " is " + std::to_string(q) + " times the smallest step");
    beam[k] = beam[k - 1] + whole;
    if (beam[k] >= static_cast<double>(ScanGeometry::kMaxBeamCount))  // before the cast below overflows
      throw ScanModelError("bearings imply a grid of more than " + std::to_string(ScanGeometry::kMaxBeamCount) +
                           " beams (the smallest bearing step is " + std::to_string(step) + " rad)");
  }
  return fitGrid(beam, b.bearing, static_cast<std::size_t>(beam.back()) + 1, tolerance);
}

}  // namespace detail

#define POLARSCAN_INSTANTIATE_SCAN_CLOUD(T)                                                              \
  template ScanGeometry inferScanGeometry<T>(const pcl::PointCloud<T>&, const ScanCloudOptions&);      \
  template PolarScan toPolarScan<T>(const pcl::PointCloud<T>&, const ScanGeometry&, const ScanCloudOptions&); \
  template PolarScan toPolarScan<T>(const pcl::PointCloud<T>&, const ScanCloudOptions&);               \
  template void fromPolarScan<T>(const PolarScan&, pcl::PointCloud<T>&);
POLARSCAN_INSTANTIATE_SCAN_CLOUD(pcl::PointXYZ)
POLARSCAN_INSTANTIATE_SCAN_CLOUD(pcl::PointXYZI)
POLARSCAN_INSTANTIATE_SCAN_CLOUD(pcl::PointXYZRGB)

}  // namespace polarscan
