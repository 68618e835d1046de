#include <polarscan/correlative/correlative_scan_matcher.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include <polarscan/common/parameter_range.h>

namespace polarscan {

namespace {
void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) throwOutOfRange("correlative", name, value, range);
}

/** Guesses farther out are refused: their cells would not fit an int. */
constexpr double kMaxCoordinate = 1e6;
/** Windows wider are refused (their cell offsets would not fit an int at any resolution down to 1 mm). */
constexpr double kMaxWindow = 1e3;

/** A pose of the search: angle index and cell offsets from the guess, with the bound of its block. */
struct Candidate {
  int angle = 0;
  int x = 0;
  int y = 0;
  double score = 0.0;  ///< mean probability of the returns at the level, less the distance penalty
};

/** The returns as grid cells for one angle of the search, at the guess's translation. */
using DiscreteScan = std::vector<Eigen::Vector2i>;

/** The offset of [lo, lo + size) closest to 0. */
int closestToZero(int lo, int size) { return std::clamp(0, lo, lo + size - 1); }

class BranchAndBound {
 public:
  BranchAndBound(const MaxGridPyramid& pyramid, const std::vector<DiscreteScan>& scans, int wx, int wy, int na,
                 double resolution, double step, const CorrelativeMatcherConfig& config)
      : pyramid_(pyramid), scans_(scans), wx_(wx), wy_(wy), na_(na), resolution_(resolution), step_(step),
        config_(config) {}

  /** The bound of the block of `level` at c: its mean over the level's maxima, less the smallest penalty of
    * its poses (the one closest to the guess). */
  double score(int level, const Candidate& c) {
    ++evaluated;
    std::uint32_t sum = 0;
    const DiscreteScan& scan = scans_[static_cast<std::size_t>(c.angle)];
    for (const Eigen::Vector2i& p : scan) sum += pyramid_.value(level, p.x() + c.x, p.y() + c.y);
    const int size = 1 << level;
    const double dx = closestToZero(c.x, size) * resolution_, dy = closestToZero(c.y, size) * resolution_;
    const double da = (c.angle - na_) * step_;
    return sum / (255.0 * scan.size()) - config_.translation_penalty * (dx * dx + dy * dy) -
           config_.rotation_penalty * da * da;
  }

  /** Depth-first: the best leaf under `candidates` (of `level`) scoring above `best`. */
  Candidate search(std::vector<Candidate>& candidates, int level, Candidate best) {
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (const Candidate& c : candidates) {
      if (c.score <= best.score) break;  // sorted: no later block can beat the best either
      if (level == 0) return c;          // the best leaf of this list
      const int half = 1 << (level - 1);
      std::vector<Candidate> children;
      children.reserve(4);
      for (int dx = 0; dx <= half; dx += half)
        for (int dy = 0; dy <= half; dy += half) {
          Candidate child{c.angle, c.x + dx, c.y + dy, 0.0};
          if (child.x > wx_ || child.y > wy_) continue;
          child.score = score(level - 1, child);
          children.push_back(child);
        }
      best = search(children, level - 1, best);
    }
    return best;
  }

  std::size_t evaluated = 0;

 private:
  const MaxGridPyramid& pyramid_;
  const std::vector<DiscreteScan>& scans_;
  int wx_, wy_, na_;
  double resolution_, step_;
  const CorrelativeMatcherConfig& config_;
};
}  // namespace

void CorrelativeMatcherConfig::validate() const {
  grid.validate();
  require(depth >= 1 && depth <= 16, "depth", depth, "1 to 16");
  require(max_range > 0.0, "max_range", max_range, "> 0");
  require(min_score >= 0.0 && min_score <= 1.0, "min_score", min_score, "[0, 1]");
  require(angular_step >= 0.0 && std::isfinite(angular_step), "angular_step", angular_step, ">= 0");
  require(translation_penalty >= 0.0 && std::isfinite(translation_penalty), "translation_penalty",
          translation_penalty, ">= 0");
  require(rotation_penalty >= 0.0 && std::isfinite(rotation_penalty), "rotation_penalty", rotation_penalty, ">= 0");
}

CorrelativeScanMatcher::CorrelativeScanMatcher(const CorrelativeMatcherConfig& config)
    : config_((config.validate(), config)) {}

void CorrelativeScanMatcher::setReference(const std::vector<PlacedScan>& scans) {
  auto grid = std::make_shared<const ProbabilityGrid>(scans, config_.grid);
  pyramid_ = std::make_shared<const MaxGridPyramid>(*grid, config_.depth);
  grid_ = std::move(grid);
}

std::vector<Eigen::Vector2d> CorrelativeScanMatcher::usedReturns(const std::vector<Eigen::Vector2d>& points,
                                                                double& farthest) const {
  const double r = config_.grid.resolution;
  std::vector<Eigen::Vector2d> used;
  std::unordered_set<std::uint64_t> seen;
  farthest = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double range = p.norm();
    if (!std::isfinite(range) || range > config_.max_range) continue;
    // The cell of the return (within max_range: its indices fit an int32), packed into one key.
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / r)), iy = static_cast<std::int64_t>(std::floor(p.y() / r));
    const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) ^ static_cast<std::uint32_t>(iy);
    if (!seen.insert(key).second) continue;
    used.push_back(p);
    farthest = std::max(farthest, range);
  }
  return used;
}

double CorrelativeScanMatcher::score(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& pose) const {
  double farthest = 0.0;
  const std::vector<Eigen::Vector2d> used = usedReturns(points, farthest);
  if (!grid_ || used.empty() || !pose.allFinite() || std::abs(pose.x()) > kMaxCoordinate ||
      std::abs(pose.y()) > kMaxCoordinate)
    return 0.0;
  const double r = grid_->resolution(), c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d& o = grid_->origin();
  double sum = 0.0;
  for (const Eigen::Vector2d& p : used)
    sum += grid_->value(static_cast<int>(std::floor((pose.x() + c * p.x() - s * p.y() - o.x()) / r)),
                        static_cast<int>(std::floor((pose.y() + s * p.x() + c * p.y() - o.y()) / r)));
  return sum / (255.0 * used.size());
}

CorrelativeMatch CorrelativeScanMatcher::match(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector3d& guess,
                                               const SearchWindow& window) const {
  CorrelativeMatch result;
  result.pose = guess.allFinite() ? guess : Eigen::Vector3d::Zero();
  if (!pyramid_) {
    result.message = "correlative match without a reference (setReference)";
    return result;
  }
  if (!guess.allFinite() || std::abs(guess.x()) > kMaxCoordinate || std::abs(guess.y()) > kMaxCoordinate) {
    result.message = "correlative match from a non-finite guess or one beyond 10^6 m";
    return result;
  }
  if (!(window.x >= 0.0 && window.y >= 0.0 && window.theta >= 0.0) || !(window.x <= kMaxWindow) ||
      !(window.y <= kMaxWindow) || !std::isfinite(window.theta)) {
    result.message = "correlative search window (" + std::to_string(window.x) + ", " + std::to_string(window.y) +
                     ", " + std::to_string(window.theta) + ") must be finite, >= 0 and at most 1000 m";
    return result;
  }
  const double r = grid_->resolution();
  double farthest = 0.0;
  const std::vector<Eigen::Vector2d> used = usedReturns(points, farthest);
  result.points = used.size();
  if (used.empty()) {
    result.message = "no return within " + std::to_string(config_.max_range) + " m to match";
    return result;
  }
  // Hess et al. 2016, Eq. (7): the step that moves the farthest return by about one cell.
  double step = config_.angular_step;
  if (step == 0.0)
    step = farthest > r ? std::acos(std::max(-1.0, 1.0 - r * r / (2.0 * farthest * farthest))) : window.theta + 1.0;
  // At most 20001 angles (a window of pi at 0.01 deg): each holds the returns' cells.
  const int na = std::min(static_cast<int>(std::ceil(window.theta / step)), 10000);
  const int wx = static_cast<int>(std::ceil(window.x / r)), wy = static_cast<int>(std::ceil(window.y / r));
  std::vector<DiscreteScan> scans(static_cast<std::size_t>(2 * na + 1));
  const Eigen::Vector2d& o = grid_->origin();
  for (int a = -na; a <= na; ++a) {
    const double theta = guess.z() + a * step;
    const double c = std::cos(theta), s = std::sin(theta);
    DiscreteScan& d = scans[static_cast<std::size_t>(a + na)];
    d.reserve(used.size());
    for (const Eigen::Vector2d& p : used) {
      const double x = guess.x() + c * p.x() - s * p.y(), y = guess.y() + s * p.x() + c * p.y();
      d.emplace_back(static_cast<int>(std::floor((x - o.x()) / r)), static_cast<int>(std::floor((y - o.y()) / r)));
    }
  }
  // The roots: blocks of the coarsest level tiling the window.
  const int top = pyramid_->depth() - 1, block = 1 << top;
  BranchAndBound bb(*pyramid_, scans, wx, wy, na, r, step, config_);
  std::vector<Candidate> roots;
  for (int a = 0; a < 2 * na + 1; ++a)
    for (int x = -wx; x <= wx; x += block)
      for (int y = -wy; y <= wy; y += block) {
        Candidate c{a, x, y, 0.0};
        c.score = bb.score(top, c);
        roots.push_back(c);
      }
  // A pose must score at least min_score: the search starts from a best just below it.
  const Candidate floor{0, 0, 0, std::nextafter(config_.min_score, -1.0)};
  const Candidate best = bb.search(roots, top, floor);
  result.evaluated = bb.evaluated;
  if (!(best.score > floor.score)) {
    result.message = "no pose within the window scores " + std::to_string(config_.min_score) + " (" +
                     std::to_string(used.size()) + " returns)";
    return result;
  }
  result.score = best.score;
  // Cell offsets move the returns by whole cells: the pose moves by as much.
  result.pose = Eigen::Vector3d(guess.x() + best.x * r, guess.y() + best.y * r,
                                std::remainder(guess.z() + (best.angle - na) * step, 2.0 * M_PI));
  result.converged = true;
  return result;
}

}  // namespace polarscan
