#include <polarscan/filters/interpolation.h>

#include <Eigen/LU>
#include <stdexcept>

namespace polarscan {

Interpolation parseInterpolation(const std::string& name) {
  if (name == "linear") return Interpolation::kLinear;
  if (name == "nearest") return Interpolation::kNearest;
  if (name == "polynomial") return Interpolation::kPolynomial;
  if (name == "cartesian") return Interpolation::kCartesian;
  throw std::invalid_argument("unknown interpolation '" + name +
                              "' (expected linear, nearest, polynomial or cartesian)");
}

const char* toString(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::kLinear: return "linear";
    case Interpolation::kNearest: return "nearest";
    case Interpolation::kPolynomial: return "polynomial";
    case Interpolation::kCartesian: return "cartesian";
  }
  return "unknown";
}

namespace {

/** Position of j between is-1 (0) and ie+1 (1), the factor of Eqs. (15), (21), (22). */
double fraction(std::size_t j, std::size_t is, std::size_t ie) {
  return static_cast<double>(j + 1 - is) / static_cast<double>(ie + 2 - is);
}

}  // namespace

double linearCurvature(const CurvatureSample& left, const CurvatureSample& right, double position) {
  const double span = right.position - left.position;
  return wrapAngle(left.value + wrapAngle(right.value - left.value) * (position - left.position) / span);
}

double nearestCurvature(double g_left, double g_right, std::size_t k, std::size_t l) {
  return 2 * k + 1 <= l + 1 ? g_left : g_right;
}

Eigen::Vector4d fitCubic(const Eigen::Vector4d& t, const Eigen::Vector4d& g) {
  Eigen::Matrix4d vandermonde;  // Eq. (20)
  for (int k = 0; k < 4; ++k) vandermonde.row(k) << t[k] * t[k] * t[k], t[k] * t[k], t[k], 1.0;
  return vandermonde.partialPivLu().solve(g);
}

Eigen::Vector2d cartesianLinear(const Eigen::Vector2d& left, const Eigen::Vector2d& right, std::size_t j,
                                std::size_t is, std::size_t ie) {
  return left + (right - left) * fraction(j, is, ie);  // Eqs. (21)-(22)
}

double reconstructChain(const Eigen::Vector2d& left, const Eigen::Vector2d& right, const Eigen::Vector2d* steps,
                        std::size_t l, Eigen::Vector2d* out) {
  const double step = (right - left).norm() / static_cast<double>(l + 1);  // Eq. (16) over l + 1 gaps
  Eigen::Vector2d p = left;
  for (std::size_t k = 0; k < l; ++k) {  // Eqs. (17)-(18)
    p += step * steps[k];
    out[k] = p;
  }
  const Eigen::Vector2d end = p + step * steps[l];
  const double closure_error = (end - right).norm();
  const Eigen::Vector2d reached = end - left;
  const double reached_sq = reached.squaredNorm();
  if (!(reached_sq > 1e-18)) return closure_error;  // the chain came back to its start: no similarity
  // Similarity about `left` as complex multiplication by (right - left) / (end - left).
  const Eigen::Vector2d target = right - left;
  const double c = (target.x() * reached.x() + target.y() * reached.y()) / reached_sq;
  const double s = (target.y() * reached.x() - target.x() * reached.y()) / reached_sq;
  for (std::size_t k = 0; k < l; ++k) {
    const Eigen::Vector2d q = out[k] - left;
    out[k] = left + Eigen::Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y());
  }
  return closure_error;
}

namespace {

/** True when beam k can serve as an outer polynomial sample beside anchor `anchor`. */
bool usableNeighbour(const RunContext& c, long k, std::size_t anchor) {
  if (k < 0 || static_cast<std::size_t>(k) >= c.points.size()) return false;
  const auto i = static_cast<std::size_t>(k);
  return !c.is_target[i] && c.segmentation.segment_index[i] >= 0 &&
         c.segmentation.segment_index[i] == c.segmentation.segment_index[anchor] && std::isfinite(c.curvature.value[i]);
}

}  // namespace

RunRestoration restoreRun(const RunContext& c, std::size_t is, std::size_t ie, Interpolation method,
                          std::vector<Eigen::Vector2d>& scratch, Eigen::Vector2d* out) {
  const std::size_t left = is - 1;
  const std::size_t right = ie + 1;
  const std::size_t l = ie - is + 1;
  const auto leftCurvature = [&](std::size_t i) {
    const CurvatureSample backward = backwardCurvature(c.points, c.segmentation, c.curvature, c.length_tolerance, i);
    return std::isfinite(backward.value) ? backward : forwardCurvature(c.segmentation, c.curvature, i);
  };
  const CurvatureSample g_left = leftCurvature(left);
  const CurvatureSample g_right = forwardCurvature(c.segmentation, c.curvature, right);
  RunRestoration result;
  result.used = method;
  if (method != Interpolation::kCartesian && !(std::isfinite(g_left.value) && std::isfinite(g_right.value)))
    result.used = Interpolation::kCartesian;
  if (result.used == Interpolation::kPolynomial &&
      !(usableNeighbour(c, static_cast<long>(is) - 2, left) && usableNeighbour(c, static_cast<long>(ie) + 2, right)))
    result.used = Interpolation::kLinear;
  // Eq. (19)'s samples g_{is-2}, g_{is-1}, g_{ie+1}, g_{ie+2} at their places; Eq. (20) needs four distinct
  // places (at a segment's end g_N = g_{N-1} shares the place of N-1).
  CurvatureSample samples[4];
  if (result.used == Interpolation::kPolynomial) {
    samples[0] = leftCurvature(is - 2);
    samples[1] = g_left;
    samples[2] = g_right;
    samples[3] = forwardCurvature(c.segmentation, c.curvature, ie + 2);
    for (int k = 0; k < 3; ++k)
      if (!(samples[k].position < samples[k + 1].position)) result.used = Interpolation::kLinear;
  }

  if (result.used == Interpolation::kCartesian) {
    for (std::size_t j = is; j <= ie; ++j) out[j - is] = cartesianLinear(c.points[left], c.points[right], j, is, ie);
    return result;
  }
  scratch.resize(l + 1);  // the unit step directions from is-1 to ie+1, step k at its middle is-1 + k + 1/2
  const auto stepMiddle = [&](std::size_t k) { return static_cast<double>(left + k) + 0.5; };
  const auto unit = [](double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); };
  if (result.used == Interpolation::kPolynomial) {
    // Eq. (19) with n = 3, in beams relative to is - 1 and angles unwrapped around g_{is-1} (well
    // conditioned at 1081 beams).
    Eigen::Vector4d t, g;
    for (int k = 0; k < 4; ++k) {
      t[k] = samples[k].position - static_cast<double>(left);
      g[k] = wrapAngle(samples[k].value - g_left.value);
    }
    const Eigen::Vector4d a = fitCubic(t, g);  // Eq. (20)
    for (std::size_t k = 0; k <= l; ++k) {
      const double x = stepMiddle(k) - static_cast<double>(left);
      scratch[k] = unit(g_left.value + ((a[0] * x + a[1]) * x + a[2]) * x + a[3]);
    }
  } else if (result.used == Interpolation::kLinear) {
    // Eq. (15) turns the direction by the same angle at every step: each step is the one before turned by it.
    const Eigen::Vector2d turn =
        unit(wrapAngle(g_right.value - g_left.value) / (g_right.position - g_left.position));
    scratch[0] = unit(linearCurvature(g_left, g_right, stepMiddle(0)));
    for (std::size_t k = 1; k <= l; ++k) {
      const Eigen::Vector2d& u = scratch[k - 1];
      scratch[k] = Eigen::Vector2d(turn.x() * u.x() - turn.y() * u.y(), turn.y() * u.x() + turn.x() * u.y());
    }
  } else {
    for (std::size_t k = 0; k <= l; ++k) scratch[k] = unit(nearestCurvature(g_left.value, g_right.value, k, l));
  }
  result.closure_error = reconstructChain(c.points[left], c.points[right], scratch.data(), l, out);
  if (!(result.closure_error <= c.max_chain_closure * (c.points[right] - c.points[left]).norm())) {  // NaN too
    result.used = Interpolation::kCartesian;
    for (std::size_t j = is; j <= ie; ++j) out[j - is] = cartesianLinear(c.points[left], c.points[right], j, is, ie);
  }
  return result;
}

}  // namespace polarscan
