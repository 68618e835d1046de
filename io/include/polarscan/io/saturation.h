#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <polarscan/io/laser_scan.h>

namespace polarscan {
namespace io {

/** \brief How a log's saturation reading is found (CarmenLogOptions::saturation, docs/file-formats.md).
  *
  * A scanner that sees nothing in range writes its maximum, and not always a listed code: the Radish logs
  * hold 51.15, 51.14, 51.06 and 81.83 as well as 81.91 or 51.16. Those readings pile up in a narrow band at
  * the top of the log's range, on beams in every direction, far above the density of the real returns just
  * below. The readings are histogrammed in bins of SaturationHistogram::kBinWidth; scanning down from the
  * highest bin, the first bin that holds at least `min_readings` readings and `min_peak_ratio` times the
  * background (the median bin count over `background_width` below `cluster_width` under it, at least 1) is
  * the top of the cluster; the cluster reaches down to the lowest bin within `cluster_width` that also
  * stands `min_peak_ratio` times above that background. It is the saturation when at most
  * `max_above_fraction` of its readings lie above it (else it is not at the top of the range) and its
  * bearings spread by at least `min_bearing_spread` (else it is one surface seen from one place). Without
  * such a cluster, a maximum the log states (`PARAM robot_front_laser_max`, the FLASER laser's) is taken
  * unless readings spread over more than `cluster_width` lie at or above it: those are real returns.
  */
struct SaturationDetection {
  /** \brief Whether a CarmenLogReader looks for the saturation (one first pass over the file); default true. */
  bool enabled = true;
  /** \brief How far below its top the cluster may reach [m]; default 0.25, range > 0. The Radish logs'
    * clusters span 0.008 m (orebro, 32.759-32.767) to 0.15 m (acapulco, 51.1-51.25). */
  float cluster_width = 0.25f;
  /** \brief Band below the cluster's reach whose median bin count is the background [m]; default 1.0,
    * range > 0. */
  float background_width = 1.0f;
  /** \brief Fewest readings in the cluster's top bin; default 20, range >= 1. The shared logs' top bins
    * hold 25 (infinite-corridor, 51.12 m) to 184330 (freiburg-campus, 81.91 m). */
  std::size_t min_readings = 20;
  /** \brief A bin is part of the cluster when it holds this many times the background or more; default 10,
    * range > 1. The shared logs' backgrounds there are 1 reading per bin (the floor). */
  float min_peak_ratio = 10.0f;
  /** \brief Most readings above the cluster, as a fraction of the cluster's; default 0.05, range [0, 1]. */
  float max_above_fraction = 0.05f;
  /** \brief Least standard deviation of the cluster's bearings [rad]; default 5 deg (0.0873), range >= 0.
    * The Radish clusters spread by 20 to 58 deg. */
  float min_bearing_spread = 0.0873f;
};

/** \brief Where a log's saturation value came from. */
enum class SaturationSource {
  kNone,     ///< neither a cluster nor a usable stated maximum: only the listed codes are no return
  kCluster,  ///< a cluster of readings at the top of the log's range
  kParam     ///< a maximum the log states in a PARAM message
};

/** \brief A log's saturation reading: readings at or above `value` are no return. */
struct Saturation {
  SaturationSource source = SaturationSource::kNone;
  /** \brief Readings at or above this are no return [m]; +inf for kNone. For kCluster the lowest reading of
    * the cluster, for kParam the stated value. */
  float value = std::numeric_limits<float>::infinity();
  /** \brief Readings at or above `value` in the log (for kParam to the bin width). */
  std::size_t readings = 0;
  /** \brief Every reading histogrammed (finite, > 0). */
  std::size_t total_readings = 0;
  /** \brief kCluster: the highest reading [m]; kParam: the highest reading at or above `value` (NaN when none). */
  float highest = std::numeric_limits<float>::quiet_NaN();
  /** \brief kCluster: the centre of the cluster's fullest bin [m] and how many readings that bin holds. */
  float mode = std::numeric_limits<float>::quiet_NaN();
  std::size_t mode_readings = 0;
  /** \brief kParam: the parameter's name and 1-based line. */
  std::string param;
  std::size_t param_line = 0;
  /** \brief Why a candidate (a cluster or a stated maximum) was not taken; empty when none was rejected. */
  std::string rejected;
};

/** \brief One line saying what was found and where it came from, e.g. "51.1 m, a cluster of 12336 readings
  * of 155841 at 51.1 m to 51.25 m (9264 at 51.15 m): readings at or above it are no return". */
std::string describe(const Saturation& saturation);

/** \brief The readings of a log at the top of its range, in bounded memory: a count, the lowest reading and
  * the bearings' sum and sum of squares per bin of kBinWidth up to kLimit (readings beyond it are only
  * counted), so at most kLimit / kBinWidth bins however long the log. */
class SaturationHistogram {
 public:
  /** \brief Bin width [m]: bins are centred on whole centimetres (logs print 1 cm or 1 mm). */
  static constexpr double kBinWidth = 0.01;
  /** \brief Readings at or beyond this are counted but not binned [m]. */
  static constexpr double kLimit = 1000.0;

  /** \brief Adds one reading [m] of a beam at `bearing` [rad]; non-finite readings and readings <= 0 are
    * not readings and are ignored. */
  void add(float range, double bearing);
  /** \brief Adds every reading of the scan (beam i at angle_min + i * angle_increment). */
  void add(const LaserScan& scan);
  /** \brief A maximum the log states [m] (`PARAM name value` on `line`); the largest stated one is kept.
    * Values that are not finite and > 0 are ignored. */
  void addStatedMaximum(const std::string& name, float value, std::size_t line);

  /** \brief Readings added (finite, > 0). */
  std::size_t readings() const { return total_; }

  /** \brief The saturation by `detection`'s rule (see SaturationDetection). */
  Saturation find(const SaturationDetection& detection = SaturationDetection()) const;

 private:
  struct Bin {
    std::uint64_t count = 0;
    float lowest = std::numeric_limits<float>::infinity();
    double bearing_sum = 0.0;
    double bearing_squares = 0.0;
  };
  /** \brief The cluster at the top, or false with `rejected` set when a pile was found but is not one. */
  bool findCluster(const SaturationDetection& d, Saturation& s) const;
  bool useStatedMaximum(const SaturationDetection& d, Saturation& s) const;

  std::vector<Bin> bins_;
  std::size_t total_ = 0;
  std::size_t beyond_ = 0;  ///< readings >= kLimit
  float highest_ = 0.0f;    ///< the highest reading added
  std::string stated_name_;
  float stated_ = 0.0f;  ///< 0: the log stated no maximum
  std::size_t stated_line_ = 0;
};

}  // namespace io
}  // namespace polarscan
