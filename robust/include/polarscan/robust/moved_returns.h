#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <polarscan/common/scan_geometry.h>
#include <polarscan/filters/restoration_targets.h>
#include <polarscan/filters/scan_points.h>
#include <polarscan/filters/segmentation.h>
#include <polarscan/registration/polar_preprocessing.h>
#include <polarscan/registration/polar_projection.h>

namespace polarscan {

/** \brief Parameters of the cross-scan detection of moved returns (beyond the paper; docs/restoration.md). */
struct MovedReturnParameters {
  /** \brief Range noise sigma_r of one return [m]; default 0.01; range >= 0. */
  double range_noise = 0.01;
  /** \brief k of the margin k sqrt(2 sigma_r^2 + sigma_p^2) past a return that the other scan's rays must
    * reach (sigma_p: the match covariance along the ray) [standard deviations]; default 3; range > 0. */
  double confidence = 3.0;
  /** \brief Smallest margin [m]; default 0.1 (a leg touching a wall stands 0.13 m in front of it, and a
    * first match in a crowd may be a few cm off); range > 0. */
  double min_margin = 0.1;
  /** \brief Beams of the other scan, nearest to a projected return, that must all reach past it [beams];
    * default 3 (the beam on each side of the bearing: no beam-width or grazing-incidence artefact passes
    * all three); range 1 to 9. */
  int neighbour_beams = 3;
  /** \brief A segment whose moved returns make up at least this share of its tested returns is a target in
    * whole, whatever its angular size [fraction]; default 0.5; range (0, 1]. */
  double segment_share = 0.5;
  /** \brief Fewest moved returns of a run that splits off a mostly static segment (a person beside a
    * wall) [beams]; default 1 (a leg against a far wall is one or two beams; a single noise outlier would
    * need 10 sigma to pass the margin); range >= 1. */
  std::size_t min_run = 2;
  /** \brief A segment whose angular width (its beams times its grid's increment) is below this many
    * increments of the other scan's grid may fall between the other scan's rays (a chair leg of a few cm),
    * so its rays passing beside it prove nothing: it gets no moved evidence [beams of the other scan];
    * default 1.5; range >= 0. */
  double min_resolved_beams = 1.5;
  /** \brief Beams by which a split-off run is widened on each side inside its segment (the mixed returns
    * between a person and the wall behind) [beams]; default 1; range 0 to 5. */
  std::size_t widen = 1;
  /** \brief Segmentation of the scans into objects (Section 3.1; ABD by default). */
  SegmentationParameters segmentation;

  /** \brief Throws std::invalid_argument naming the first parameter out of range. */
  void validate(double angle_increment) const;
};

/** \brief What the other scan says about one return. */
enum class ReturnEvidence : std::uint8_t {
  kNoReturn,  ///< the beam has no return
  kUnseen,    ///< the other scan gives no evidence: outside its view, its rays stop in front, or no return
  kStatic,    ///< the other scan saw a surface there (within the margin)
  kMoved,     ///< every nearest ray of the other scan passed through where the return stands
};

/** \brief Per-beam evidence and the targets of one scan. */
struct MovedReturns {
  std::vector<ReturnEvidence> evidence;
  /** \brief Runs of beams to restore or remove, reason kMoved, in bearing order, not overlapping. */
  std::vector<RestorationTarget> targets;
  std::size_t moved_count = 0;
  std::size_t target_beam_count = 0;
};

/** \brief Detects what moved between two scans by cross-scan consistency (free-space carving).
  *
  * After a first match, every return of a scan is projected into the other scan's polar frame (PSM's
  * Eqs. 1-2). It is *moved* when the other scan's `neighbour_beams` rays nearest its bearing all returned
  * from more than a margin beyond it: the other sensor saw through the place where it stands, so what
  * stood there was not there at the other time. The margin is k sqrt(2 sigma_r^2 + sigma_p^2), at least
  * min_margin, where sigma_p^2 = lambda_max(Sigma_xy) + rho^2 Sigma_theta (the first match's covariance
  * moved to the return at range rho). A return some ray stops at is *static*; anything else is *unseen*.
  *
  * Decisions are per segment (ABD, Section 3.1). A segment narrower than min_resolved_beams of the other
  * scan's beams may lie between its rays and gives no evidence. A segment whose moved returns make up segment_share of
  * its tested (moved or static) returns is a target whatever its size (a leg at 3 m, a door panel seen
  * through in the other scan); inside other segments, runs of at least min_run moved returns (unseen ones
  * may interrupt a run, static ones end it) are split off, widened by `widen` beams (a person beside a
  * wall comes off the wall). Small static objects that both scans agree on give static evidence and stay.
  */
class MovedReturnDetector {
 public:
  explicit MovedReturnDetector(const MovedReturnParameters& parameters = MovedReturnParameters());

  void setParameters(const MovedReturnParameters& parameters) { parameters_ = parameters; }
  const MovedReturnParameters& getParameters() const { return parameters_; }

  /** \brief Detects the moved returns of `scan` against `other`.
    * \param other_pose pose of the other scan's sensor in `scan`'s frame (x [m], y [m], theta [rad]).
    * \param covariance covariance of that pose [m^2, rad^2]; only its size matters.
    * \throws std::invalid_argument for parameters out of range, ScanModelError for a malformed scan. */
  const MovedReturns& detect(const PolarScan& scan, const PolarScan& other, const Eigen::Vector3d& other_pose,
                             const Eigen::Matrix3d& covariance);

  const MovedReturns& getResult() const { return result_; }
  /** \brief The segmentation (Section 3.1, with getParameters().segmentation) of the last detect()'s scan;
    * made only where a return moved, so that it has targets (else empty). */
  const ScanSegmentation& getSegmentation() const { return segmentation_; }

 private:
  void classifyReturns(const PolarScan& scan, const PolarScan& other, const Eigen::Vector3d& other_pose,
                       const Eigen::Matrix3d& covariance);
  void decidePerSegment(const PolarScan& scan, const PolarScan& other);
  void addTarget(std::size_t first, std::size_t last);

  MovedReturnParameters parameters_;
  MovedReturns result_;
  PreprocessedScan projected_input_;
  BeamTable beams_;
  ProjectedScan projected_;
  ScanGeometry directions_geometry_;
  ScanPoints directions_;
  ScanPoints points_;
  ScanSegmentation segmentation_;
};

}  // namespace polarscan
