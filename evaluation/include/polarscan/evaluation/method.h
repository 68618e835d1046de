#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <polarscan/filters/interpolation.h>

namespace polarscan {
namespace evaluation {

/** \brief A method string, matcher or interpolation name that cannot be parsed; the message names it. */
class MethodError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/** \brief The scan matcher of a method. */
enum class MatcherKind {
  kPsm,    ///< polarscan::PolarScanMatching (Diosi & Kleeman 2007)
  kIcp,    ///< pcl::IterativeClosestPoint, SVD point-to-point in 3D on the NaN-free clouds
  kIcp2d,  ///< pcl::IterativeClosestPoint with pcl::registration::TransformationEstimation2D
  kNdt2d,  ///< pcl::NormalDistributionsTransform2D (Biber & Strasser 2003)
};

/** \brief Where the restoration targets come from. */
enum class TargetSource {
  kPaper,  ///< each scan on its own, Eqs. (13)-(14) (ScanRestoration)
  kMoved,  ///< cross-scan detection after a first match (RobustScanMatching)
};

/** \brief What `polarscan eval` and `polarscan match` run: a matcher, optionally after restoring both
  * scans with ScanRestoration (Lee et al. 2013, Section 3) and the given interpolation (Section 3.4), or
  * inside RobustScanMatching, which detects what moved between the scans and removes it (no
  * interpolation) or restores it (with one).
  *
  * Written `MATCHER[+wide][+refine][+INTERPOLATION][+moved]`: matcher `psm`, `icp`, `icp2d`, `ndt2d`;
  * `+wide` runs the matcher from the pose of a correlative search around the guess (CorrelativeScanMatching,
  * the wide basin); `+refine` polishes the match by point-to-line alignment to the reference scan's lines,
  * from the match and from the guess (PointToLineRefinement, as SLAM refines against its local map);
  * interpolation `linear`, `nearest`, `polynomial`, `cartesian`; e.g. "psm", "psm+wide", "psm+wide+refine",
  * "psm+linear", "icp+cartesian", "psm+moved" (moved returns removed), "psm+linear+moved" (restored with the
  * linear interpolation).
  */
struct Method {
  MatcherKind matcher = MatcherKind::kPsm;
  /** \brief Restoration run on both scans before matching (or of the moved targets); none when empty. */
  std::optional<Interpolation> restore;
  /** \brief Where the targets come from; default kPaper. */
  TargetSource targets = TargetSource::kPaper;
  /** \brief Start the matcher from a correlative search's pose (`+wide`); default false. */
  bool wide = false;
  /** \brief Polish the match by point-to-line alignment (`+refine`); default false. */
  bool refine = false;
};

bool operator==(const Method& a, const Method& b);
inline bool operator!=(const Method& a, const Method& b) { return !(a == b); }

/** \brief "psm", "icp", "icp2d" or "ndt2d". */
std::string toString(MatcherKind matcher);
/** \brief The method string, e.g. "psm+linear"; parseMethod(toString(m)) == m. */
std::string toString(const Method& method);

/** \brief Parses a matcher name (case-sensitive). \throws MethodError listing the valid names. */
MatcherKind parseMatcherKind(const std::string& name);
/** \brief Parses `MATCHER[+wide][+refine][+INTERPOLATION][+moved]`. \throws MethodError naming the bad part and the valid names. */
Method parseMethod(const std::string& text);
/** \brief Parses a comma-separated list ("psm,psm+linear,icp"); empty items and duplicates are errors.
  * \throws MethodError. */
std::vector<Method> parseMethodList(const std::string& text);

/** \brief psm, psm+moved, psm+linear+moved, the paper's PSM variants (psm+linear, psm+nearest,
  * psm+polynomial, psm+cartesian), then icp, icp+moved and icp+linear: the default of `polarscan eval`. */
std::vector<Method> defaultMethods();

}  // namespace evaluation
}  // namespace polarscan
