// exp(-x) for the scan matcher's kernel score, exp(-d²/sigma) per beam (Grisetti et al. 2007,
// GMapping's ScanMatcher::score), evaluated about 2 million times per 30-particle update. libm's
// exp costs a call and its special-case checks per beam; this inline form is branch-free on the
// hot path. Method (table-driven, as libm implementations do): -x·log2 e = m + j/64 + r with
// integers m, j ∈ [0, 64) and |r| ≤ 1/128, so exp(-x) = 2^m · 2^(j/64) · e^g with g = r·ln2
// computed from x without cancellation (Cody-Waite split of ln 2); 2^(j/64) comes from a 64-entry
// table and e^g (|g| ≤ ln2/128) from its Taylor series to degree 5 (truncation < 1e-16).
// Pure arithmetic in the default rounding mode: the same input gives the same output on every run
// of a build.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mwf::slam::rbpf {

namespace exp_neg_detail {
inline const std::array<double, 64>& Exp2Table() {
  static const std::array<double, 64> table = [] {
    std::array<double, 64> t{};
    for (int j = 0; j < 64; ++j) t[static_cast<std::size_t>(j)] = std::exp2(j / 64.0);
    return t;
  }();
  return table;
}
}  // namespace exp_neg_detail

// exp(-x) for x ≥ 0 with relative error below 2e-15; 0 for x ≥ 708 (past the smallest normal
// double); NaN for NaN. Negative x is not supported (callers pass squared distances).
inline double ExpNeg(double x) {
  if (!(x < 708.0)) return x != x ? x : 0.0;
  constexpr double kLog2eTimes64 = 92.332482616893656;  // 64 / ln 2
  // ln 2 / 64 split Cody-Waite style: kHi has 21 trailing zero bits, so n · kHi is exact.
  constexpr double kLn2Over64Hi = 6.93147180369123816490e-01 / 64.0;
  constexpr double kLn2Over64Lo = 1.90821492927058770002e-10 / 64.0;
  constexpr double kRound = 6755399441055744.0;  // 1.5 · 2^52: adding it rounds to an integer
  const double n = ((-x * kLog2eTimes64) + kRound) - kRound;
  const double g = (-x - n * kLn2Over64Hi) - n * kLn2Over64Lo;
  const auto k = static_cast<std::int64_t>(n);
  const double p = 1.0 + g * (1.0 + g * (0.5 + g * (1.0 / 6.0 + g * (1.0 / 24.0 + g * (1.0 / 120.0)))));
  const std::uint64_t bits = static_cast<std::uint64_t>((k >> 6) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return scale * exp_neg_detail::Exp2Table()[static_cast<std::size_t>(k & 63)] * p;
}

}  // namespace mwf::slam::rbpf
