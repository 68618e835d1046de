// The one translation unit that instantiates PCL's ICP and NDT (each costs ~12 s / 1 GB to compile).
#include <polarscan/evaluation/method_runner.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <polarscan/common/planar_pose.h>
#include <polarscan/correlative/correlative_scan_matching.h>
#include <polarscan/filters/scan_restoration.h>
#include <polarscan/registration/polar_scan_matching.h>
#include <polarscan/robust/robust_scan_matching.h>

#include "guarded_ndt_2d.h"

namespace polarscan {
namespace evaluation {

namespace {

using Point = pcl::PointXYZ;
using Registration = pcl::Registration<Point, Point>;
using Clock = std::chrono::steady_clock;

/** Farthest return and guess a match uses [m]: no 2D laser scanner measures 10 km. */
constexpr double kMaxMatchRange = 1e4;

double microsecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

/** Reads pcl::Registration's protected iteration counter through a member pointer (legal for any
  * Registration object, unlike a downcast). */
struct IterationCounter : Registration {
  static int of(const Registration& registration) { return registration.*(&IterationCounter::nr_iterations_); }
};

std::size_t finiteCount(const ScanCloud& cloud) {
  std::size_t n = 0;
  for (const auto& p : cloud.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) ++n;
  return n;
}

Registration::Ptr makeIcp(const IcpConfig& config, bool planar) {
  auto icp = std::make_shared<pcl::IterativeClosestPoint<Point, Point>>();
  icp->setMaxCorrespondenceDistance(config.max_correspondence_distance);
  icp->setMaximumIterations(config.max_iterations);
  icp->setTransformationEpsilon(config.transformation_epsilon);
  icp->setEuclideanFitnessEpsilon(config.euclidean_fitness_epsilon);
  if (planar)
    icp->setTransformationEstimation(std::make_shared<pcl::registration::TransformationEstimation2D<Point, Point>>());
  return icp;
}

Registration::Ptr makeNdt2d(const Ndt2dConfig& config) {
  auto ndt = std::make_shared<GuardedNdt2d<Point>>(kMaxMatchRange);
  ndt->setGridCentre(Eigen::Vector2f::Zero());
  ndt->setGridStep(Eigen::Vector2f::Constant(static_cast<float>(config.grid_step)));
  ndt->setGridExtent(Eigen::Vector2f::Constant(static_cast<float>(config.grid_extent)));
  ndt->setOptimizationStepSize(config.optimization_step);
  ndt->setMaximumIterations(config.max_iterations);
  ndt->setTransformationEpsilon(config.transformation_epsilon);
  // NDT2D compares the cosine of the step's rotation with this value.
  ndt->setTransformationRotationEpsilon(config.transformation_rotation_epsilon > 0.0
                                            ? std::cos(config.transformation_rotation_epsilon)
                                            : 0.0);
  return ndt;
}

Registration::Ptr makeBaseMatcher(const Method& method, const MatcherConfig& config) {
  switch (method.matcher) {
    case MatcherKind::kPsm: {
      auto psm = std::make_shared<PolarScanMatching<Point, Point>>();
      psm->setConfig(config.psm);
      if (config.psm_sensor) psm->setSensorPreset(*config.psm_sensor);
      return psm;
    }
    case MatcherKind::kIcp: return makeIcp(config.icp, false);
    case MatcherKind::kIcp2d: return makeIcp(config.icp, true);
    case MatcherKind::kNdt2d: return makeNdt2d(config.ndt2d);
  }
  throw MethodError("unknown matcher");
}

/** The method's matcher; with moved targets inside RobustScanMatching (remove, or restore with the
  * method's interpolation). */
Registration::Ptr makeMatcher(const Method& method, const MatcherConfig& config) {
  Registration::Ptr matcher = makeBaseMatcher(method, config);
  if (method.wide) {
    auto wide = std::make_shared<CorrelativeScanMatching<Point, Point>>();
    wide->setConfig(config.wide);
    wide->setSearchWindow(config.wide_window);
    wide->setRefinement(matcher);
    matcher = wide;
  }
  if (method.refine) {
    auto refine = std::make_shared<PointToLineRefinement<Point, Point>>();
    refine->setConfig(config.refine);
    refine->setMatcher(matcher);
    matcher = refine;
  }
  if (method.targets != TargetSource::kMoved) return matcher;
  auto robust = std::make_shared<RobustScanMatching<Point, Point>>();
  RobustMatchingConfig robust_config = config.robust;
  robust_config.restoration = config.restoration;
  robust_config.handling = method.restore ? MovedTargetHandling::kRestore : MovedTargetHandling::kRemove;
  if (method.restore) robust_config.restoration.interpolation = *method.restore;
  robust->setConfig(robust_config);
  robust->setMatcher(matcher);
  return robust;
}

}  // namespace

struct MethodRunner::Impl {
  Method method;
  MatcherConfig config;
  Registration::Ptr matcher;
  ScanRestoration<Point> restoration;

  /** Whether both scans are restored on their own before matching (paper targets). */
  bool restoresEachScan() const { return method.restore && method.targets == TargetSource::kPaper; }

  /** Restores `in` into `out` (a copy when the method has no restoration). */
  void restore(const ScanCloud& in, ScanCloud& out) {
    if (restoresEachScan()) {
      restoration.setInputCloud(std::make_shared<ScanCloud>(in));
      restoration.filter(out);
      if (!restoration.getFailureMessage().empty()) throw ScanModelError(restoration.getFailureMessage());
      return;
    }
    out = in;
  }

  /** The cloud the matcher sees: PSM takes the beam layout with NaN, ICP and NDT the finite points.
    * Returns beyond kMaxMatchRange are no returns for every matcher: PCL's kd-tree squares coordinates in
    * float, so a point 1e20 m away became inf there, then NaN in ICP's estimate, then an assert (a fuzz
    * finding). */
  ScanCloud::Ptr matcherInput(const ScanCloud& scan) const {
    const auto usable = [](const Point& p) {
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::hypot(p.x, p.y) <= kMaxMatchRange;
    };
    auto cloud = std::make_shared<ScanCloud>();
    if (method.matcher == MatcherKind::kPsm || method.targets == TargetSource::kMoved) {  // the beam layout
      *cloud = scan;
      const float nan = std::numeric_limits<float>::quiet_NaN();
      for (Point& p : cloud->points)
        if (!usable(p)) p.x = p.y = p.z = nan;
    } else {
      cloud->header = scan.header;
      for (const Point& p : scan.points)
        if (usable(p)) cloud->push_back(p);
    }
    return cloud;
  }
};

MethodRunner::MethodRunner(const Method& method, const MatcherConfig& config)
    : impl_(std::make_unique<Impl>()) {
  impl_->method = method;
  impl_->config = config;
  impl_->matcher = makeMatcher(method, config);
  impl_->restoration.setParameters(config.restoration);
  if (method.restore) impl_->restoration.setInterpolation(*method.restore);
}

MethodRunner::~MethodRunner() = default;
MethodRunner::MethodRunner(MethodRunner&&) noexcept = default;
MethodRunner& MethodRunner::operator=(MethodRunner&&) noexcept = default;

const Method& MethodRunner::getMethod() const { return impl_->method; }
const MatcherConfig& MethodRunner::getConfig() const { return impl_->config; }

MatchOutcome MethodRunner::match(const ScanCloud& reference, const ScanCloud& current,
                                 const Eigen::Vector3d& guess) {
  MatchOutcome outcome;
  outcome.pose = guess;
  if (!guess.allFinite() || guess.head<2>().norm() > kMaxMatchRange) {
    // Farther than any return: PCL's NDT 2D cast such a pose's grid cell to int (UB, a fuzz finding).
    outcome.reason = guess.allFinite() ? "the guess lies farther than 10 km" : "the guess is not finite";
    if (!guess.allFinite()) outcome.pose.setZero();
    return outcome;
  }
  try {
    ScanCloud restored_reference, restored_current;
    const auto restore_start = Clock::now();
    impl_->restore(reference, restored_reference);
    impl_->restore(current, restored_current);
    if (impl_->restoresEachScan()) outcome.restore_us = microsecondsSince(restore_start);

    const std::size_t min_points = impl_->config.min_valid_points;
    if (finiteCount(restored_reference) < min_points || finiteCount(restored_current) < min_points) {
      outcome.reason = "fewer than " + std::to_string(min_points) + " finite points in a scan";
      return outcome;
    }

    const auto match_start = Clock::now();
    Registration& matcher = *impl_->matcher;
    matcher.setInputTarget(impl_->matcherInput(restored_reference));
    matcher.setInputSource(impl_->matcherInput(restored_current));
    ScanCloud aligned;
    matcher.align(aligned, planarTransform(guess));
    outcome.match_us = microsecondsSince(match_start);
    outcome.iterations = IterationCounter::of(matcher);

    const Eigen::Matrix4f transform = matcher.getFinalTransformation();
    if (!transform.allFinite()) {
      outcome.reason = "the matcher returned a non-finite transform";
      return outcome;
    }
    outcome.pose = planarPose(transform);
    outcome.converged = matcher.hasConverged();
    if (const auto* robust = dynamic_cast<const RobustScanMatching<Point, Point>*>(&matcher)) {
      if (!outcome.converged) outcome.reason = robust->getFailureMessage();
      outcome.covariance = robust->getCovariance();
      // Detection and removal or restoration of both scans: restoration time, as for the paper's targets.
      outcome.restore_us = robust->getCleaningMicroseconds();
      outcome.match_us = std::max(0.0, outcome.match_us - outcome.restore_us);
    } else if (const auto* refine = dynamic_cast<const PointToLineRefinement<Point, Point>*>(&matcher)) {
      if (!outcome.converged) outcome.reason = refine->getFailureMessage();
      outcome.covariance = refine->getCovariance();
    } else if (const auto* psm = dynamic_cast<const PolarScanMatching<Point, Point>*>(&matcher)) {
      if (!outcome.converged) outcome.reason = psm->getFailureMessage();
      outcome.covariance = psm->getCovariance();
    } else if (const auto* ndt = dynamic_cast<const GuardedNdt2d<Point>*>(&matcher)) {
      if (!outcome.converged) outcome.reason = ndt->getFailureMessage();
    }
    if (!outcome.converged && outcome.reason.empty()) outcome.reason = matcher.getClassName() + " did not converge";
  } catch (const std::exception& e) {
    outcome.converged = false;
    outcome.pose = guess;
    outcome.reason = e.what();
  }
  return outcome;
}

}  // namespace evaluation
}  // namespace polarscan
