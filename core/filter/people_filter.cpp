// People filter, paper Section II-B, and its point-level precision/recall.
#include "core/filter/people_filter.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/types/beam_directions.hpp"

namespace mwf::filter {

FilterConfig LoadFilterConfig(config::MapReader& r) {
  FilterConfig c;
  r.Read("zeta_m", &c.zeta_m, config::Greater(0.0));
  std::string mode = ToString(c.mode);
  r.Read("mode", &mode);
  if (mode == "people")
    c.mode = FilterMode::kPeople;
  else if (mode == "legs")
    c.mode = FilterMode::kLegs;
  else if (mode == "people_and_legs")
    c.mode = FilterMode::kPeopleAndLegs;
  else
    r.Expect(false, "mode", "one of people, legs, people_and_legs");
  r.Finish();
  return c;
}

YAML::Node ToYaml(const FilterConfig& c) {
  YAML::Node n;
  n["zeta_m"] = config::NumberNode(c.zeta_m);
  n["mode"] = ToString(c.mode);
  return n;
}

std::string ToString(FilterMode mode) {
  switch (mode) {
    case FilterMode::kPeople: return "people";
    case FilterMode::kLegs: return "legs";
    case FilterMode::kPeopleAndLegs: return "people_and_legs";
  }
  return "people";
}

std::vector<bool> PersonBeams(const LaserScan& scan, const std::vector<Eigen::Vector2d>& centres, double zeta_m) {
  std::vector<bool> marked(scan.size(), false);
  if (centres.empty()) return marked;
  const double z2 = zeta_m * zeta_m;
  const auto dirs = BeamDirections::Of(scan);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const Eigen::Vector2d p = dirs->Point(scan, i);
    for (const Eigen::Vector2d& c : centres)
      if ((p - c).squaredNorm() < z2) {
        marked[i] = true;
        break;
      }
  }
  return marked;
}

LaserScan RemoveBeams(const LaserScan& scan, const std::vector<bool>& marked) {
  if (marked.size() != scan.size()) throw std::invalid_argument("RemoveBeams: mask size differs from the scan");
  LaserScan out = scan;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!marked[i]) continue;
    out.ranges[i] = std::numeric_limits<float>::quiet_NaN();
    if (i < out.intensities.size()) out.intensities[i] = 0.0f;
  }
  return out;
}

std::vector<Eigen::Vector2d> FilterCentres(const FilterConfig& config, const std::vector<PersonTrack>& people,
                                           const std::vector<Eigen::Vector2d>& legs, const Pose2& scan_in_odom) {
  const Pose2 odom_in_scan = scan_in_odom.Inverse();
  std::vector<Eigen::Vector2d> out;
  auto add = [&](const Eigen::Vector2d& p) {
    if (p.allFinite()) out.push_back(odom_in_scan.Transform(p));
  };
  if (config.mode != FilterMode::kLegs)
    for (const PersonTrack& p : people) add(p.position);
  if (config.mode != FilterMode::kPeople)
    for (const Eigen::Vector2d& l : legs) add(l);
  return out;
}

FilterResult FilterScan(const LaserScan& scan, const FilterConfig& config, const std::vector<PersonTrack>& people,
                        const std::vector<Eigen::Vector2d>& legs, const Pose2& scan_in_odom) {
  FilterResult r;
  r.removed = PersonBeams(scan, FilterCentres(config, people, legs, scan_in_odom), config.zeta_m);
  r.scan = RemoveBeams(scan, r.removed);
  return r;
}

double FilterScore::Precision() const {
  const std::size_t d = true_positives + false_positives;
  return d == 0 ? 1.0 : static_cast<double>(true_positives) / static_cast<double>(d);
}

double FilterScore::Recall() const {
  const std::size_t d = true_positives + false_negatives;
  return d == 0 ? 1.0 : static_cast<double>(true_positives) / static_cast<double>(d);
}

FilterScore& FilterScore::operator+=(const FilterScore& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  true_negatives += o.true_negatives;
  return *this;
}

FilterScore ScoreFilter(const LaserScan& original, const std::vector<bool>& removed, const std::vector<bool>& is_person) {
  if (removed.size() != original.size() || is_person.size() != original.size())
    throw std::invalid_argument("ScoreFilter: masks must have one entry per beam");
  FilterScore s;
  for (std::size_t i = 0; i < original.size(); ++i) {
    if (!original.IsValid(i)) continue;
    if (removed[i] && is_person[i]) ++s.true_positives;
    else if (removed[i]) ++s.false_positives;
    else if (is_person[i]) ++s.false_negatives;
    else ++s.true_negatives;
  }
  return s;
}

}  // namespace mwf::filter
