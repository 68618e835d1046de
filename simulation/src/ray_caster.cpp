#include <polarscan/simulation/ray_caster.h>

#include <polarscan/simulation/portable_random.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace polarscan {
namespace simulation {

Pose2 relativePose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  Pose2 r;
  r.x = c * dx + s * dy;
  r.y = -s * dx + c * dy;
  r.theta = std::atan2(std::sin(b.theta - a.theta), std::cos(b.theta - a.theta));
  return r;
}

Pose2 composePose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  Pose2 r;
  r.x = a.x + c * b.x - s * b.y;
  r.y = a.y + s * b.x + c * b.y;
  r.theta = std::atan2(std::sin(a.theta + b.theta), std::cos(a.theta + b.theta));
  return r;
}

RangeSensor RangeSensor::fromModel(SensorModel model, double noise_sigma) {
  const SensorSpec spec = sensorSpec(model);
  RangeSensor s;
  s.geometry = spec.geometry;
  s.range_min = spec.range_min;
  s.range_max = spec.range_max;
  s.noise_sigma = noise_sigma;
  return s;
}

namespace {

double hitSegment(const WallSegment& w, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  const Eigen::Vector2d e = w.b - w.a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d ao = w.a - o;
  const double t = (ao.x() * e.y() - ao.y() * e.x()) / denom;  // along the ray
  const double u = (ao.x() * d.y() - ao.y() * d.x()) / denom;  // along the wall
  return (t > 1e-9 && u >= 0.0 && u <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

double hitDisc(const Disc& c, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  const Eigen::Vector2d oc = o - c.center;
  const double b = oc.dot(d);
  const double q = oc.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - q;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 1e-9 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

double castRay(const Scene& scene, const Eigen::Vector2d& origin, double bearing) {
  const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : scene.walls) best = std::min(best, hitSegment(w, origin, d));
  for (const auto& c : scene.discs) best = std::min(best, hitDisc(c, origin, d));
  return best;
}

PolarScan castScan(const Scene& scene, const Pose2& pose, const RangeSensor& sensor, std::mt19937* rng) {
  sensor.geometry.validate();
  if (sensor.noise_sigma < 0.0) throw std::invalid_argument("castScan: noise_sigma must be >= 0");
  if (sensor.noise_sigma > 0.0 && rng == nullptr) throw std::invalid_argument("castScan: noise needs an rng");
  PolarScan scan;
  scan.geometry = sensor.geometry;
  scan.ranges.assign(sensor.geometry.beam_count, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Vector2d origin(pose.x, pose.y);
  for (std::size_t i = 0; i < sensor.geometry.beam_count; ++i) {
    double r = castRay(scene, origin, pose.theta + sensor.geometry.bearing(i));
    if (!std::isfinite(r) || r > sensor.range_max) continue;
    if (sensor.noise_sigma > 0.0) r += sensor.noise_sigma * standardNormal(*rng);
    if (r < sensor.range_min || r > sensor.range_max) continue;
    scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

}  // namespace simulation
}  // namespace polarscan
