// Private to bench/eval: nearest-neighbour queries over a 2-D point set (nanoflann 1.4 kd-tree).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nanoflann.hpp>
#include <utility>
#include <vector>

namespace mwf::eval {

class NearestIndex {
 public:
  // Indexes `points` (kept by reference: they must outlive the index). Requires a non-empty set.
  explicit NearestIndex(const std::vector<Eigen::Vector2d>& points)
      : adaptor_{points}, tree_(std::make_unique<Tree>(2, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {}

  NearestIndex(const NearestIndex&) = delete;
  NearestIndex& operator=(const NearestIndex&) = delete;

  // Index and squared distance of the point nearest to q.
  std::pair<std::size_t, double> Nearest(const Eigen::Vector2d& q) const {
    std::size_t index = 0;
    double dist2 = 0.0;
    const double query[2] = {q.x(), q.y()};
    tree_->knnSearch(query, 1, &index, &dist2);
    return {index, dist2};
  }

 private:
  struct Adaptor {
    const std::vector<Eigen::Vector2d>& pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][static_cast<Eigen::Index>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 2,
                                                   std::size_t>;
  Adaptor adaptor_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace mwf::eval
