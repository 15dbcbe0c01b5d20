#include "core/slam/rbpf/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mwf::slam::rbpf {

std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double gain) {
  if (log_weights.empty()) return {};
  double lmax = log_weights.front();
  for (double l : log_weights) {
    if (!std::isfinite(l)) throw std::invalid_argument("NormalizeLogWeights: non-finite log weight");
    lmax = std::max(lmax, l);
  }
  std::vector<double> w(log_weights.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) sum += (w[i] = std::exp(gain * (log_weights[i] - lmax)));
  for (double& v : w) v /= sum;  // sum >= 1: the best particle contributes exp(0)
  return w;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double sq = 0.0;
  for (double w : weights) sq += w * w;
  return sq > 0.0 ? 1.0 / sq : 0.0;
}

std::vector<int> LowVarianceResample(const std::vector<double>& weights, Rng& rng) {
  const std::size_t n = weights.size();
  std::vector<int> out;
  out.reserve(n);
  if (n == 0) return out;
  const double step = 1.0 / static_cast<double>(n);
  const double r = rng.Uniform() * step;
  double c = weights[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > c && i + 1 < n) c += weights[++i];
    out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace mwf::slam::rbpf
