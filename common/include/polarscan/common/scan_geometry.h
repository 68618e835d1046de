#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace polarscan {

/** \brief A scan, its cloud or its file does not fit the scan model; the message names what. */
class ScanModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** \brief The regular bearing grid of a 2D laser scanner: bearing_i = angle_min + i * angle_increment.
  *
  * Bearings are measured in the sensor frame, counter-clockwise from +x, in radians.
  */
struct ScanGeometry {
  /** \brief Bearing of beam 0 [rad]; any finite value, typically -fov/2. */
  double angle_min = 0.0;
  /** \brief Angle between consecutive beams [rad]; > 0 (beams are counter-clockwise). */
  double angle_increment = 0.0;
  /** \brief Number of beams on the grid; 2 to kMaxBeamCount. */
  std::size_t beam_count = 0;

  /** \brief The most beams a scan may have: 100000, four times the finest planar scanners (25200 beams of
    * 0.014 deg over 360 deg). Larger grids are rejected with a message (validate()) instead of taking
    * minutes per match: PSM's orientation search grows with beams times the window in beams (see
    * docs/reliability.md for the measured time and memory at this bound). */
  static constexpr std::size_t kMaxBeamCount = 100000;

  /** \brief Bearing of beam i [rad]. */
  double bearing(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  /** \brief Bearing of the last beam [rad]. */
  double angleMax() const { return bearing(beam_count == 0 ? 0 : beam_count - 1); }
  /** \brief Field of view from first to last beam [rad] (= (N - 1) * increment). */
  double fieldOfView() const { return angleMax() - angle_min; }
  /** \brief Nearest beam index of a bearing, or -1 when it lies more than half a beam outside the grid. */
  long beamIndex(double bearing) const;
  /** \brief True when the grid is usable: finite values, increment > 0, 2 to kMaxBeamCount beams. */
  bool isValid() const;
  /** \brief Throws ScanModelError naming the first invalid field. */
  void validate() const;

  /** \brief A grid of `beams` beams spanning `fov` radians centred on +x, increment fov / (N - 1). */
  static ScanGeometry centered(std::size_t beams, double fov);
};

bool operator==(const ScanGeometry& a, const ScanGeometry& b);
inline bool operator!=(const ScanGeometry& a, const ScanGeometry& b) { return !(a == b); }

/** \brief A scan in polar form: one range per beam in bearing order, NaN where there was no return. */
struct PolarScan {
  ScanGeometry geometry;
  /** \brief Ranges [m], size geometry.beam_count; NaN marks "no return". */
  std::vector<float> ranges;

  /** \brief Number of beams with a finite range. */
  std::size_t validCount() const;
};

/** \brief Laser scanners with known geometry and range limits (see registration presets for PSM). */
enum class SensorModel {
  kSickLms200_181,  ///< SICK LMS200, 181 beams over 180 deg, 0.1-10 m (PSM reference preset)
  kSickLms200_361,  ///< SICK LMS200, 361 beams over 180 deg at 0.5 deg, 0.1-10 m
  kHokuyoUrg04lx,   ///< Hokuyo URG-04LX, 682 beams over 240 deg, 0.02-5.3 m (PSM reference preset)
  kHokuyoUtm30lx,   ///< Hokuyo UTM-30LX, 1081 beams over 270 deg, 0.1-30 m (PSM caps range at 7 m)
  kHokuyoUtm30lx_181,  ///< UTM-30LX decimated to 1 deg over 180 deg, 181 beams, as in Lee et al. (2013)
};

/** \brief Beam grid and range limits of a sensor model. */
struct SensorSpec {
  ScanGeometry geometry;
  double range_min = 0.0;  ///< [m]
  double range_max = 0.0;  ///< [m]
  const char* name = "";
};

/** \brief The specification of a sensor model. */
SensorSpec sensorSpec(SensorModel model);

/** \brief Parses "lms200", "lms200-361", "urg04lx", "utm30lx", "utm30lx-181"; throws ScanModelError. */
SensorModel parseSensorModel(const std::string& name);

}  // namespace polarscan
