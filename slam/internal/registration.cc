#include "slam/internal/registration.h"

#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "common/option_rules.h"

namespace wb {
namespace internal {

namespace {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;

// Exact k-nearest-neighbour search in our own k-d tree behind PCL's search
// interface. Debian's FLANN opens an OpenMP parallel region for every single
// query, and on a 1-core budget its futex calls cost more than the search.
class KdTreeSearch : public pcl::search::KdTree<pcl::PointXYZ> {
 public:
  using Ptr = pcl::shared_ptr<KdTreeSearch>;

  void setInputCloud(const PointCloudConstPtr& cloud, const IndicesConstPtr& indices = IndicesConstPtr()) override {
    input_ = cloud;
    indices_ = indices;
    order_.clear();
    if (indices) {
      order_.assign(indices->begin(), indices->end());
    } else {
      order_.resize(cloud->size());
      std::iota(order_.begin(), order_.end(), 0);
    }
    nodes_.clear();
    if (!order_.empty()) Build(0, static_cast<int>(order_.size()), 0);
  }

  int nearestKSearch(const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    k_indices.clear();
    k_sqr_distances.clear();
    if (nodes_.empty() || k <= 0) return 0;
    Search(0, point, static_cast<size_t>(k), k_indices, k_sqr_distances);
    return static_cast<int>(k_indices.size());
  }

  int radiusSearch(const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override {
    nearestKSearch(point, max_nn > 0 ? static_cast<int>(max_nn) : static_cast<int>(order_.size()), k_indices,
                   k_sqr_distances);
    size_t n = 0;
    while (n < k_indices.size() && k_sqr_distances[n] <= radius * radius) ++n;
    k_indices.resize(n);
    k_sqr_distances.resize(n);
    return static_cast<int>(n);
  }

 private:
  static constexpr int kLeafSize = 8;
  struct Node {
    int begin = 0, end = 0;    // range of order_
    int axis = -1;             // -1: leaf
    float split = 0.0f;
    int left = -1, right = -1;
  };

  float Coordinate(int index, int axis) const { return (*input_)[static_cast<size_t>(index)].data[axis]; }

  int Build(int begin, int end, int depth) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({begin, end, -1, 0.0f, -1, -1});
    if (end - begin <= kLeafSize) return id;
    // Split the widest axis at the median.
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (int i = begin; i < end; ++i) {
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], Coordinate(order_[static_cast<size_t>(i)], a));
        hi[a] = std::max(hi[a], Coordinate(order_[static_cast<size_t>(i)], a));
      }
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    }
    const int mid = (begin + end) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
      const float ca = Coordinate(a, axis), cb = Coordinate(b, axis);
      return ca < cb || (ca == cb && a < b);
    });
    const float split = Coordinate(order_[static_cast<size_t>(mid)], axis);
    const int left = Build(begin, mid, depth + 1);
    const int right = Build(mid, end, depth + 1);
    nodes_[static_cast<size_t>(id)].axis = axis;
    nodes_[static_cast<size_t>(id)].split = split;
    nodes_[static_cast<size_t>(id)].left = left;
    nodes_[static_cast<size_t>(id)].right = right;
    return id;
  }

  // Keeps the k best (distance, index) pairs sorted ascending; ties by index.
  void Search(int id, const pcl::PointXYZ& q, size_t k, pcl::Indices& idx, std::vector<float>& d2) const {
    const Node& node = nodes_[static_cast<size_t>(id)];
    if (node.axis < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int p = order_[static_cast<size_t>(i)];
        const pcl::PointXYZ& t = (*input_)[static_cast<size_t>(p)];
        const float dx = t.x - q.x, dy = t.y - q.y, dz = t.z - q.z;
        const float d = dx * dx + dy * dy + dz * dz;
        if (idx.size() == k && (d > d2.back() || (d == d2.back() && p > idx.back()))) continue;
        size_t pos = idx.size();
        while (pos > 0 && (d2[pos - 1] > d || (d2[pos - 1] == d && idx[pos - 1] > p))) --pos;
        idx.insert(idx.begin() + static_cast<long>(pos), p);
        d2.insert(d2.begin() + static_cast<long>(pos), d);
        if (idx.size() > k) {
          idx.pop_back();
          d2.pop_back();
        }
      }
      return;
    }
    const float delta = q.data[node.axis] - node.split;
    const int near = delta < 0.0f ? node.left : node.right;
    const int far = delta < 0.0f ? node.right : node.left;
    Search(near, q, k, idx, d2);
    if (idx.size() < k || delta * delta <= d2.back()) Search(far, q, k, idx, d2);
  }

  std::vector<int> order_;
  std::vector<Node> nodes_;
};

PclCloud::Ptr ToPcl(const Cloud& points_m) {
  PclCloud::Ptr cloud(new PclCloud);
  cloud->reserve(points_m.size());
  for (const Eigen::Vector3d& p : points_m) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  return cloud;
}

Eigen::Matrix4f Se2ToMatrix(const Se2& X) { return LiftToIsometry3d(X).matrix().cast<float>(); }

Se2 MatrixToSe2(const Eigen::Matrix4f& M) {
  Eigen::Isometry3d T;
  T.matrix() = M.cast<double>();
  return ProjectToSe2(T);
}

}  // namespace

struct ScanMatcher2d::Impl {
  PclCloud::Ptr target;
  KdTreeSearch::Ptr tree{new KdTreeSearch};
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
};

bool Icp2dOptions::IsValid(std::string* why) const {
  if (max_correspondence_m.empty()) return Require(false, "max_correspondence_m must hold a distance per pass", why);
  for (const double distance_m : max_correspondence_m) {
    if (!RequirePositive(distance_m, "max_correspondence_m", why)) return false;
  }
  return RequireAtLeast(max_iterations, 1, "max_iterations", why) &&
         RequirePositive(transformation_epsilon, "transformation_epsilon", why) &&
         RequirePositive(rotation_epsilon_rad, "rotation_epsilon_rad", why) &&
         RequirePositive(inlier_distance_m, "inlier_distance_m", why);
}

bool GicpOptions::IsValid(std::string* why) const {
  return RequirePositive(max_correspondence_m, "max_correspondence_m", why) &&
         RequireAtLeast(correspondence_randomness, 1, "correspondence_randomness", why) &&
         RequireAtLeast(max_iterations, 1, "max_iterations", why) &&
         RequirePositive(transformation_epsilon, "transformation_epsilon", why);
}

ScanMatcher2d::ScanMatcher2d(const Cloud& target_m) : impl_(std::make_unique<Impl>()) {
  // An ICP restart far from any fit finding too few correspondences is an
  // expected, checked outcome (not converged), not an error to print.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  impl_->target = ToPcl(target_m);
  impl_->tree->setInputCloud(impl_->target);
  impl_->icp.setInputTarget(impl_->target);
  impl_->icp.setSearchMethodTarget(impl_->tree, true);
  impl_->icp.setTransformationEstimation(
      pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>::Ptr(
          new pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>));
}

ScanMatcher2d::~ScanMatcher2d() = default;

Icp2dResult ScanMatcher2d::Align(const Cloud& source_m, const Se2& T_target_source_guess,
                                 const Icp2dOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ICP: " + why);
  Icp2dResult result;
  result.T_target_source = T_target_source_guess;
  if (source_m.size() < 3 || impl_->target->size() < 3) return result;
  impl_->icp.setInputSource(ToPcl(source_m));
  impl_->icp.setMaximumIterations(options.max_iterations);
  // Converged only once both the translation and the rotation steps are tiny:
  // PCL's default rotation threshold (cos = 0.99999, 4.5 mrad per step) stops a
  // sparse scan that turns slowly long before it has turned far enough.
  impl_->icp.setTransformationEpsilon(options.transformation_epsilon);
  impl_->icp.setTransformationRotationEpsilon(std::cos(options.rotation_epsilon_rad));
  impl_->icp.setEuclideanFitnessEpsilon(0.0);
  PclCloud aligned;
  result.converged = true;
  for (const double distance_m : options.max_correspondence_m) {
    impl_->icp.setMaxCorrespondenceDistance(distance_m);
    impl_->icp.align(aligned, Se2ToMatrix(result.T_target_source));
    result.converged = result.converged && impl_->icp.hasConverged();
    result.T_target_source = MatrixToSe2(impl_->icp.getFinalTransformation());
  }
  Score(source_m, result.T_target_source, options.inlier_distance_m, &result.inlier_ratio, &result.inlier_rmse_m);
  return result;
}

void ScanMatcher2d::Score(const Cloud& source_m, const Se2& T_target_source, double inlier_distance_m,
                          double* inlier_ratio, double* inlier_rmse_m) const {
  std::vector<int> index(1);
  std::vector<float> distance_m2(1);
  int inliers = 0;
  double sum_m2 = 0.0;
  for (const Eigen::Vector3d& p : source_m) {
    const Eigen::Vector3d q = T_target_source * p;
    const pcl::PointXYZ query(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    if (impl_->tree->nearestKSearch(query, 1, index, distance_m2) < 1) continue;
    if (distance_m2[0] <= inlier_distance_m * inlier_distance_m) {
      ++inliers;
      sum_m2 += distance_m2[0];
    }
  }
  *inlier_ratio = source_m.empty() ? 0.0 : static_cast<double>(inliers) / static_cast<double>(source_m.size());
  *inlier_rmse_m = inliers > 0 ? std::sqrt(sum_m2 / inliers) : 0.0;
}

struct GicpMatcher::Impl {
  GicpOptions options;
  size_t target_size = 0;
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
};

GicpMatcher::GicpMatcher(const GicpOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("GICP: " + why);
  impl_->options = options;
  impl_->gicp.setSearchMethodSource(KdTreeSearch::Ptr(new KdTreeSearch));
  impl_->gicp.setSearchMethodTarget(KdTreeSearch::Ptr(new KdTreeSearch));
  impl_->gicp.setMaxCorrespondenceDistance(options.max_correspondence_m);
  impl_->gicp.setCorrespondenceRandomness(options.correspondence_randomness);
  impl_->gicp.setMaximumIterations(options.max_iterations);
  impl_->gicp.setTransformationEpsilon(options.transformation_epsilon);
}

GicpMatcher::~GicpMatcher() = default;

void GicpMatcher::SetTarget(const Cloud& target_m) {
  impl_->target_size = target_m.size();
  // PCL prints an error for an empty target; Align does not use one that small anyway.
  if (!target_m.empty()) impl_->gicp.setInputTarget(ToPcl(target_m));
}

GicpResult GicpMatcher::Align(const Cloud& source_m, const Eigen::Isometry3d& T_target_source_guess) {
  GicpResult result;
  result.T_target_source = T_target_source_guess;
  const size_t needed = static_cast<size_t>(impl_->options.correspondence_randomness);
  if (source_m.size() < needed || impl_->target_size < needed) return result;
  impl_->gicp.setInputSource(ToPcl(source_m));
  PclCloud aligned;
  impl_->gicp.align(aligned, T_target_source_guess.matrix().cast<float>());
  result.converged = impl_->gicp.hasConverged();
  // PCL computes in float: re-orthonormalise, or poses chained from it stop being rigid.
  const Eigen::Matrix4d M = impl_->gicp.getFinalTransformation().cast<double>();
  result.T_target_source = Eigen::Isometry3d::Identity();
  result.T_target_source.linear() = Eigen::Quaterniond(M.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  result.T_target_source.translation() = M.topRightCorner<3, 1>();
  result.fitness_m2 = impl_->gicp.getFitnessScore();
  return result;
}

Cloud VoxelDownsample(const Cloud& points_m, double leaf_m) {
  if (points_m.empty() || !(leaf_m > 0.0)) return points_m;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(ToPcl(points_m));
  const float leaf = static_cast<float>(leaf_m);
  grid.setLeafSize(leaf, leaf, leaf);
  PclCloud filtered;
  grid.filter(filtered);
  Cloud out;
  out.reserve(filtered.size());
  for (const pcl::PointXYZ& p : filtered) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace internal
}  // namespace wb
