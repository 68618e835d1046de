#include <polarscan/common/scan_geometry.h>

#include <algorithm>
#include <cmath>

namespace polarscan {

long ScanGeometry::beamIndex(double b) const {
  if (!isValid()) return -1;
  const long i = std::lround((b - angle_min) / angle_increment);
  return (i < 0 || i >= static_cast<long>(beam_count)) ? -1 : i;
}

bool ScanGeometry::isValid() const {
  return std::isfinite(angle_min) && std::isfinite(angle_increment) && angle_increment > 0.0 &&
         beam_count >= 2 && beam_count <= kMaxBeamCount && (beam_count - 1) * angle_increment <= 2.0 * M_PI + 1e-9;
}

void ScanGeometry::validate() const {
  if (!std::isfinite(angle_min)) throw ScanModelError("scan geometry: angle_min is not finite");
  if (!std::isfinite(angle_increment) || angle_increment <= 0.0)
    throw ScanModelError("scan geometry: angle_increment must be > 0 rad, got " + std::to_string(angle_increment));
  if (beam_count < 2) throw ScanModelError("scan geometry: beam_count must be >= 2, got " + std::to_string(beam_count));
  if (beam_count > kMaxBeamCount)
    throw ScanModelError("scan geometry: " + std::to_string(beam_count) + " beams is more than the " +
                         std::to_string(kMaxBeamCount) + " a scan may have");
  if ((beam_count - 1) * angle_increment > 2.0 * M_PI + 1e-9)
    throw ScanModelError("scan geometry: field of view exceeds 360 deg");
}

ScanGeometry ScanGeometry::centered(std::size_t beams, double fov) {
  ScanGeometry g;
  g.beam_count = beams;
  g.angle_increment = beams > 1 ? fov / static_cast<double>(beams - 1) : 0.0;
  g.angle_min = -0.5 * fov;
  return g;
}

bool operator==(const ScanGeometry& a, const ScanGeometry& b) {
  const auto close = [](double u, double v) { return std::abs(u - v) <= 1e-9 * std::max(1.0, std::abs(u)); };
  return a.beam_count == b.beam_count && close(a.angle_min, b.angle_min) && close(a.angle_increment, b.angle_increment);
}

std::size_t PolarScan::validCount() const {
  return static_cast<std::size_t>(std::count_if(ranges.begin(), ranges.end(), [](float r) { return std::isfinite(r); }));
}

SensorSpec sensorSpec(SensorModel model) {
  const double deg = M_PI / 180.0;
  switch (model) {
    case SensorModel::kSickLms200_181: return {ScanGeometry::centered(181, 180 * deg), 0.1, 10.0, "lms200"};
    case SensorModel::kSickLms200_361: return {ScanGeometry::centered(361, 180 * deg), 0.1, 10.0, "lms200-361"};
    case SensorModel::kHokuyoUrg04lx: return {ScanGeometry::centered(682, 240 * deg), 0.02, 5.3, "urg04lx"};
    case SensorModel::kHokuyoUtm30lx: return {ScanGeometry::centered(1081, 270 * deg), 0.1, 30.0, "utm30lx"};
    case SensorModel::kHokuyoUtm30lx_181: return {ScanGeometry::centered(181, 180 * deg), 0.1, 30.0, "utm30lx-181"};
  }
  throw ScanModelError("unknown sensor model");
}

SensorModel parseSensorModel(const std::string& name) {
  for (SensorModel m : {SensorModel::kSickLms200_181, SensorModel::kSickLms200_361, SensorModel::kHokuyoUrg04lx,
                        SensorModel::kHokuyoUtm30lx, SensorModel::kHokuyoUtm30lx_181})
    if (name == sensorSpec(m).name) return m;
  throw ScanModelError("unknown sensor '" + name + "' (expected lms200, lms200-361, urg04lx, utm30lx, utm30lx-181)");
}

}  // namespace polarscan
