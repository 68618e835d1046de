// Private to method_runner.cpp, the one translation unit that instantiates PCL's NDT 2D.
#pragma once

#include <string>

#include <pcl/registration/ndt_2d.h>

namespace polarscan {
namespace evaluation {

/** \brief pcl::NormalDistributionsTransform2D whose Newton iterations stop, with a reason, once the
  * estimate is no longer finite or has left `max_translation` of the origin.
  *
  * PCL casts every transformed point's grid cell to int at the start of each iteration, which is undefined
  * for a NaN or far estimate (a fuzz finding: a hostile scan pair drove NDT 2D's Newton step to NaN, and the
  * next iteration cast it). PCL calls its visualisation hook after each step, before that cast: the hook
  * here ends the iterations there, and align() returns the last estimate that was finite with
  * hasConverged() false and getFailureMessage() saying why. Thread safety: as PCL's registrations, one
  * object per thread. */
template <typename PointT>
class GuardedNdt2d : public pcl::NormalDistributionsTransform2D<PointT, PointT> {
 public:
  using Base = pcl::NormalDistributionsTransform2D<PointT, PointT>;

  /** \param[in] max_translation farthest estimate from the origin that is still iterated on [m], > 0 */
  explicit GuardedNdt2d(double max_translation) : max_translation_(max_translation) {
    this->update_visualizer_ = [this](const pcl::PointCloud<PointT>&, const pcl::Indices&,
                                      const pcl::PointCloud<PointT>&, const pcl::Indices&) {
      const Eigen::Matrix4f& estimate = this->transformation_;
      if (!estimate.allFinite() || estimate.template block<2, 1>(0, 3).norm() > max_translation_) throw Diverged{};
    };
  }

  /** \brief Why the last align() failed: empty after a converged one, or when NDT 2D's own stop rule ended
    * it unconverged (its iteration limit). */
  const std::string& getFailureMessage() const { return failure_message_; }

 protected:
  void computeTransformation(pcl::PointCloud<PointT>& output, const Eigen::Matrix4f& guess) override {
    failure_message_.clear();
    try {
      Base::computeTransformation(output, guess);
    } catch (const Diverged&) {
      this->converged_ = false;
      this->final_transformation_ = this->previous_transformation_;  // the estimate before the bad step
      failure_message_ = "NDT 2D diverged: its Newton step left the estimate " +
                         std::string(this->transformation_.allFinite() ? "farther than " + std::to_string(max_translation_) +
                                                                             " m from the origin"
                                                                       : "not finite");
    }
  }

 private:
  struct Diverged {};
  double max_translation_;
  std::string failure_message_;
};

}  // namespace evaluation
}  // namespace polarscan
