// Scoring sector from radian or degree options (sector_options.hpp).
#include "bench/eval_tracking/sector_options.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace mwf::eval_tracking {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One bound from its two forms; `name` is "min-angle" or "max-angle".
double Bound(const std::optional<double>& rad, const std::optional<double>& deg, const char* name, double none) {
  const std::string opt = std::string("--") + name;
  if (rad && deg) throw std::runtime_error(opt + " and " + opt + "-deg both given: use one");
  if (rad) {
    if (!std::isfinite(*rad) || std::abs(*rad) > M_PI)
      throw std::runtime_error(opt + " " + Num(*rad) + ": not a bearing in radians (|a| <= pi = 3.14159); for " +
                               "degrees use " + opt + "-deg " + Num(*rad));
    return *rad;
  }
  if (deg) {
    if (!std::isfinite(*deg) || std::abs(*deg) > 180.0)
      throw std::runtime_error(opt + "-deg " + Num(*deg) + ": not a bearing in degrees (|a| <= 180)");
    return *deg * M_PI / 180.0;
  }
  return none;
}

}  // namespace

std::pair<double, double> SectorFromOptions(const SectorOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  const double lo = Bound(o.min_rad, o.min_deg, "min-angle", -inf), hi = Bound(o.max_rad, o.max_deg, "max-angle", inf);
  if (!(lo < hi))
    throw std::runtime_error("the scoring sector is empty: min angle " + Num(lo) + " rad must be below max angle " +
                             Num(hi) + " rad (--min-angle[-deg] < --max-angle[-deg])");
  return {lo, hi};
}

}  // namespace mwf::eval_tracking
