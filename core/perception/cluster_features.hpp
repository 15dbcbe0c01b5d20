// The 17 cluster features of Leigh et al. 2015 (leg_tracker's cluster_features; the first 13 after
// Arras et al. 2007, "Using boosted features for the detection of people in 2D range data").
// Own implementation; definitions follow leg_tracker's order. Notation: the cluster has n points
// p_1..p_n in beam order, mean m, component-wise median d; interior points are p_2..p_{n-1}; the
// signed angle ∠(a, b) = atan2(a×b, a·b) wrapped to [0, 2π). For n too small for a feature, it is 0.
//  0 num_points           n
//  1 std                  sqrt(Σ|p_i − m|² / (n − 1))
//  2 avg_median_dev       Σ|p_i − d| / n
//  3 width                |p_n − p_1|
//  4 linearity            Σ (distance of p_i to the total-least-squares line through m)²  (= smallest eigenvalue of the scatter)
//  5 circularity          Σ (r − |p_i − c|)² for the algebraic (Kåsa) circle fit (c, r); = linearity when the points are collinear
//  6 radius               r of that circle fit, capped at kMaxRadius (100 m) for (near-)collinear points
//  7 boundary_length      Σ_{i<n} |p_{i+1} − p_i|
//  8 boundary_regularity  population standard deviation of the n − 1 segment lengths |p_{i+1} − p_i|
//  9 mean_curvature       mean over interior points of the Menger curvature 4·area(p_{i−1},p_i,p_{i+1}) / (abc)
// 10 mean_angular_diff    mean over interior points of ∠(p_{i+1} − p_i, p_{i−1} − p_i)
// 11 iav_mean             mean over interior points of the inscribed angle ∠(p_n − p_i, p_1 − p_i)
// 12 iav_std              population standard deviation of those inscribed angles
// 13 distance             |d| (distance of the median point from the laser)
// 14 distance_per_point   |d| / n
// 15 occluded_next        0 if beam (last + 1) exists and is a valid return farther than p_n, else 1
// 16 occluded_prev        0 if beam (first − 1) exists and is a valid return farther than p_1, else 1
// (15/16 are leg_tracker's "occluded right"/"occluded left".) All features are finite for any input.
#pragma once

#include <array>

#include "core/perception/segmentation.hpp"
#include "core/types/laser_scan.hpp"

namespace mwf::perception {

inline constexpr int kNumFeatures = 17;
inline constexpr double kMaxRadius = 100.0;  // m, radius feature of (near-)collinear clusters
using FeatureVector = std::array<float, kNumFeatures>;

// Short names of the features, in order (for reports).
const std::array<const char*, kNumFeatures>& FeatureNames();

// Computes the 17 features of `cluster`, a cluster of `scan` (the scan is needed for the occlusion
// features). A cluster with no points gives all zeros.
FeatureVector ComputeFeatures(const Cluster& cluster, const LaserScan& scan);

}  // namespace mwf::perception
