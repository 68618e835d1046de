#include <stdexcept>
#include <string>

#include <pcl/point_types.h>

#include <polarscan/robust/impl/robust_scan_matching.hpp>

namespace polarscan {

const char* toString(MovedTargetHandling handling) {
  return handling == MovedTargetHandling::kRemove ? "remove" : "restore";
}

void RobustMatchingConfig::validate(double angle_increment) const {
  detection.validate(angle_increment);
  restoration.validate(angle_increment);
  if (max_rounds < 1 || max_rounds > 10)
    throw std::invalid_argument("robust matching max_rounds = " + std::to_string(max_rounds) + " is out of range (1 to 10)");
  if (!(fallback_translation_sigma >= 0.0) || !(fallback_rotation_sigma >= 0.0))
    throw std::invalid_argument("robust matching fallback sigmas must be >= 0");
}

template class RobustScanMatching<pcl::PointXYZ, pcl::PointXYZ>;
template class RobustScanMatching<pcl::PointXYZI, pcl::PointXYZI>;
template class RobustScanMatching<pcl::PointXYZRGB, pcl::PointXYZRGB>;

}  // namespace polarscan
