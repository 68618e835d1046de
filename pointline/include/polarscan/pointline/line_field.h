#pragma once

#include <cstddef>
#include <optional>

#include <Eigen/Core>

namespace polarscan {

/** \brief A line near a query point: a point on it and its unit normal (the field's frame). */
struct MapLine {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  std::size_t points = 0;  ///< points the line was fitted to
};

/** \brief What the point-to-line refinement aligns to (refineScan()): the line near a point. A LocalMap
  * fits it to the returns of many scans, ScanLines takes it from the segments of one scan. */
class LineField {
 public:
  virtual ~LineField() = default;
  /** \brief The line near `point` (the field's frame [m]), or none where the field has no line there. */
  virtual std::optional<MapLine> line(const Eigen::Vector2d& point) const = 0;
};

}  // namespace polarscan
