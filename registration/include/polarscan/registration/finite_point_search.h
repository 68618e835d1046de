#pragma once

#include <pcl/search/kdtree.h>

namespace polarscan {

/** \brief A pcl::search::KdTree that tolerates the NaN placeholders of scan clouds.
  *
  * setInputCloud only remembers the cloud; the tree is built on its finite points on the first query, so
  * matchers that never search (PolarScanMatching) never pay for it. Queries with a non-finite point
  * return no neighbour and +infinity as distance, so pcl::Registration::getFitnessScore skips them.
  */
template <typename PointT>
class FiniteTargetSearch : public pcl::search::KdTree<PointT> {
 public:
  using PointCloudConstPtr = typename pcl::search::KdTree<PointT>::PointCloudConstPtr;
  using pcl::search::KdTree<PointT>::nearestKSearch;
  using pcl::search::KdTree<PointT>::radiusSearch;

  FiniteTargetSearch() = default;

  void setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override;

  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                   unsigned int max_nn = 0) const override;

 private:
  /** \brief Builds the tree on the finite points once; false when there are none. */
  bool ensureTree() const;

  PointCloudConstPtr pending_cloud_;
  pcl::IndicesConstPtr pending_indices_;
  mutable bool built_ = false;
  mutable bool empty_ = true;
};

}  // namespace polarscan

#include <polarscan/registration/impl/finite_point_search.hpp>
