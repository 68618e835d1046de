#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <polarscan/filters/scan_points.h>

namespace polarscan {

/** \brief How consecutive scan points are split into segments (Section 3.1). */
enum class SegmentationMethod {
  kAdaptiveBreakpoint,  ///< adaptive breakpoint detector (ABD), Eqs. (6)-(9); the paper's choice
  kDistance,            ///< fixed distance threshold of PSM, Eq. (5)
};

/** \brief Parses "abd" (or "adaptive") and "distance"; throws std::invalid_argument naming the value. */
SegmentationMethod parseSegmentationMethod(const std::string& name);
/** \brief "abd" or "distance". */
const char* toString(SegmentationMethod method);

/** \brief Parameters of the segmentation. */
struct SegmentationParameters {
  /** \brief Method; default kAdaptiveBreakpoint. */
  SegmentationMethod method = SegmentationMethod::kAdaptiveBreakpoint;
  /** \brief ABD angle lambda of the virtual planar obstacle [rad]; default 10 deg; range
    * (angle increment, pi/2]. */
  double lambda = 10.0 * M_PI / 180.0;
  /** \brief ABD range-noise term sigma of Eq. (9) [m]; default 0.01 (Figure 2's caption); range >= 0. */
  double sigma = 0.01;
  /** \brief Distance threshold D of Eq. (5) [m]; default 0.1; range > 0. */
  double distance = 0.1;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate(double angle_increment) const;

  /** \brief Same method and values: two segmentations made with them are the same. */
  bool operator==(const SegmentationParameters& o) const {
    return method == o.method && lambda == o.lambda && sigma == o.sigma && distance == o.distance;
  }
};

/** \brief A segment: the beams first..last (inclusive), all with a return, no breakpoint inside. */
struct Segment {
  std::size_t first = 0;
  std::size_t last = 0;
  /** \brief Number of scan points l_i. */
  std::size_t size() const { return last - first + 1; }
};

/** \brief Result of segmenting one scan. */
struct ScanSegmentation {
  /** \brief Segments in bearing order. */
  std::vector<Segment> segments;
  /** \brief Per beam: 1 when the point is a breakpoint (ends a segment next to a discontinuity or a
    * beam without return). */
  std::vector<std::uint8_t> breakpoint;
  /** \brief Per beam: index into `segments`, -1 for a beam without return. */
  std::vector<int> segment_index;
};

/** \brief Radius D_max of the ABD threshold circle around the previous point, Eq. (9) [m].
  * \param previous_range r_{i-1} [m]; \param increment delta phi [rad]; \param lambda [rad];
  * \param sigma [m]. */
double adaptiveBreakpointThreshold(double previous_range, double increment, double lambda, double sigma);

/** \brief Splits a scan into segments.
  *
  * Two consecutive beams are separated when one has no return, or when the distance between their
  * points exceeds D_max of Eq. (9) (ABD; r_{i-1} is the range of the earlier beam) or reaches D of
  * Eq. (5). Both points of a separation are breakpoints. Segments are the runs between separations,
  * so three consecutive breakpoints make the middle one a one-point segment (rule 2 of Section 3.1).
  */
void segmentScan(const PolarScan& scan, const ScanPoints& points, const SegmentationParameters& parameters,
                 ScanSegmentation& out);

}  // namespace polarscan
