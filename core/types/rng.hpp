// Deterministic random streams: one generator per (scenario seed, component name), so adding a
// component never shifts another's stream (DESIGN.md "Randomness and determinism"). The
// distributions are our own so results do not depend on the standard library's implementation.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace mwf {

class Rng {
 public:
  // Stream for component `name` under scenario seed `seed`.
  Rng(std::uint64_t seed, std::string_view name) : state_(Mix(seed ^ Fnv1a(name))) {
    if (state_ == 0) state_ = 0x9E3779B97F4A7C15ull;
  }
  explicit Rng(std::uint64_t seed) : Rng(seed, "") {}

  // Next 64 random bits (xorshift64* over a splitmix-mixed seed).
  std::uint64_t Next() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1Dull;
  }
  // Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Normal with the given mean and standard deviation (Box–Muller, one value per call).
  double Normal(double mean = 0.0, double stddev = 1.0) {
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  // A generator for a sub-component, derived from this one's seed material.
  Rng Child(std::string_view name) const { return Rng(state_, name); }

 private:
  static std::uint64_t Fnv1a(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
  }
  static std::uint64_t Mix(std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace mwf
