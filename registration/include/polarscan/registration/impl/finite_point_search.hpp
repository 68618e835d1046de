#pragma once

#include <cmath>
#include <limits>

#include <polarscan/registration/finite_point_search.h>

namespace polarscan {

template <typename PointT>
void FiniteTargetSearch<PointT>::setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices) {
  pending_cloud_ = cloud;
  pending_indices_ = indices;
  this->input_ = cloud;
  this->indices_ = indices;
  built_ = false;
}

template <typename PointT>
bool FiniteTargetSearch<PointT>::ensureTree() const {
  if (built_) return !empty_;
  built_ = true;
  empty_ = true;
  if (!pending_cloud_) return false;
  auto finite = std::make_shared<pcl::Indices>();
  const auto consider = [&](pcl::index_t i) {
    const PointT& p = (*pending_cloud_)[static_cast<std::size_t>(i)];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite->push_back(i);
  };
  if (pending_indices_)
    for (pcl::index_t i : *pending_indices_) consider(i);
  else
    for (std::size_t i = 0; i < pending_cloud_->size(); ++i) consider(static_cast<pcl::index_t>(i));
  if (finite->empty()) return false;
  // The tree is logically part of the (const) query: build it now.
  const_cast<FiniteTargetSearch*>(this)->pcl::search::KdTree<PointT>::setInputCloud(pending_cloud_, finite);
  empty_ = false;
  return true;
}

template <typename PointT>
int FiniteTargetSearch<PointT>::nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                                                std::vector<float>& k_sqr_distances) const {
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z) || !ensureTree()) {
    k_indices.assign(static_cast<std::size_t>(std::max(k, 1)), -1);
    k_sqr_distances.assign(static_cast<std::size_t>(std::max(k, 1)), std::numeric_limits<float>::infinity());
    return 0;
  }
  return pcl::search::KdTree<PointT>::nearestKSearch(point, k, k_indices, k_sqr_distances);
}

template <typename PointT>
int FiniteTargetSearch<PointT>::radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                                              std::vector<float>& k_sqr_distances, unsigned int max_nn) const {
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z) || !ensureTree()) {
    k_indices.clear();
    k_sqr_distances.clear();
    return 0;
  }
  return pcl::search::KdTree<PointT>::radiusSearch(point, radius, k_indices, k_sqr_distances, max_nn);
}

}  // namespace polarscan
