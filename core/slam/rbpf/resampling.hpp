// Particle weights and adaptive resampling (Grisetti, Stachniss, Burgard 2007 §V; Doucet's N_eff
// criterion; low-variance resampling as in Thrun, Burgard, Fox, Probabilistic Robotics, Table 4.4).
#pragma once

#include <vector>

#include "core/types/rng.hpp"

namespace mwf::slam::rbpf {

// Normalised weights from accumulated log-likelihoods: w_i ∝ exp(gain · (l_i − max l)), summing to 1.
// GMapping uses gain = 1 / (ogain · N) to flatten the very peaked laser likelihood.
std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double gain);

// Effective sample size 1 / Σ w_i² of normalised weights (N for uniform weights, 1 for one particle).
double EffectiveSampleSize(const std::vector<double>& weights);

// Low-variance (systematic) resampling: returns weights.size() parent indices, in increasing order;
// particle i is drawn floor or ceil of N·w_i times. Weights must be normalised.
std::vector<int> LowVarianceResample(const std::vector<double>& weights, Rng& rng);

}  // namespace mwf::slam::rbpf
