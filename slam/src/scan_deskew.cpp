#include <polarscan/slam/scan_deskew.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

void ScanTiming::validate() const {
  if (!(sweep_duration >= 0.0) || !std::isfinite(sweep_duration))
    throw std::invalid_argument("scan timing sweep_duration = " + std::to_string(sweep_duration) + " must be >= 0");
  if (!(interlace_delay >= 0.0) || !std::isfinite(interlace_delay))
    throw std::invalid_argument("scan timing interlace_delay = " + std::to_string(interlace_delay) + " must be >= 0");
}

double ScanTiming::beamTime(std::size_t i, std::size_t beams) const {
  const double along = beams > 1 ? static_cast<double>(i) / static_cast<double>(beams - 1) - 0.5 : 0.0;
  const double sweep = (i % 2 == 1 ? 0.5 : -0.5) * interlace_delay;
  return along * sweep_duration + sweep;
}

std::vector<Eigen::Vector2d> deskewedPoints(const PolarScan& scan, const Pose2& velocity, const ScanTiming& timing,
                                            double max_range) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  const bool still = timing.instantaneous() || !velocity.allFinite() || velocity.isZero(0.0);
  const std::size_t n = scan.ranges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r <= 0.0 || r > max_range) continue;
    const double b = scan.geometry.bearing(i);
    const Eigen::Vector2d p(r * std::cos(b), r * std::sin(b));
    if (still) {
      points.push_back(p);
      continue;
    }
    // The sensor at the beam's time, seen from the middle: the constant velocity integrated over dt.
    const Pose2 at = velocity * timing.beamTime(i, n);
    const double c = std::cos(at.z()), s = std::sin(at.z());
    points.emplace_back(at.x() + c * p.x() - s * p.y(), at.y() + s * p.x() + c * p.y());
  }
  return points;
}

}  // namespace slam
}  // namespace polarscan
