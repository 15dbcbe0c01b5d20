// People filter of the paper's Section II-B: scan points within ζ of a tracked person (or leg)
// are removed before the scan goes to SLAM.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/people.hpp"
#include "core/types/pose2.hpp"

namespace mwf::filter {

// kPeople: distance to person tracks (the paper); kLegs: distance to leg tracks; kPeopleAndLegs:
// either.
enum class FilterMode { kPeople, kLegs, kPeopleAndLegs };

struct FilterConfig {
  double zeta_m = 0.35;  // ζ (Table II): a point closer than this to a track is a person's
  FilterMode mode = FilterMode::kPeople;
  bool operator==(const FilterConfig&) const = default;
};

// Reads `zeta_m` (> 0) and `mode` (people | legs | people_and_legs); rejects unknown keys.
FilterConfig LoadFilterConfig(config::MapReader& reader);
// The mapping LoadFilterConfig reads, every key written: LoadFilterConfig(ToYaml(c)) == c.
YAML::Node ToYaml(const FilterConfig& c);
// "people", "legs" or "people_and_legs".
std::string ToString(FilterMode mode);

// Per beam: true when the beam is a valid return lying within zeta_m of any of the centres
// (positions in the scan frame). Invalid beams are never marked.
std::vector<bool> PersonBeams(const LaserScan& scan, const std::vector<Eigen::Vector2d>& centres_in_scan,
                              double zeta_m);

// Copy of `scan` with every marked beam turned into a no-return: its range becomes NaN (ROS
// REP 117: "no valid measurement", so mappers neither hit nor clear along that beam) and its
// intensity 0. Size, angles and all other beams are unchanged. `marked` must have scan.size() entries.
LaserScan RemoveBeams(const LaserScan& scan, const std::vector<bool>& marked);

// The centres a config filters by: person positions and/or leg positions, both given in the
// odometry frame, returned in the scan frame (scan_in_odom = pose of the scan frame in odom).
std::vector<Eigen::Vector2d> FilterCentres(const FilterConfig& config, const std::vector<PersonTrack>& people_in_odom,
                                           const std::vector<Eigen::Vector2d>& legs_in_odom,
                                           const Pose2& scan_in_odom);

// Result of one filtering: the filtered scan and which beams were removed.
struct FilterResult {
  LaserScan scan;
  std::vector<bool> removed;
};

// PersonBeams + RemoveBeams for the centres chosen by config.mode.
FilterResult FilterScan(const LaserScan& scan, const FilterConfig& config,
                        const std::vector<PersonTrack>& people_in_odom, const std::vector<Eigen::Vector2d>& legs_in_odom,
                        const Pose2& scan_in_odom);

// Point-level confusion counts of a filter against per-beam ground truth, over valid beams only.
struct FilterScore {
  std::size_t true_positives = 0;   // removed and a person's
  std::size_t false_positives = 0;  // removed but static
  std::size_t false_negatives = 0;  // kept but a person's
  std::size_t true_negatives = 0;
  // TP / (TP + FP); 1 when nothing was removed.
  double Precision() const;
  // TP / (TP + FN); 1 when there was no person point.
  double Recall() const;
  FilterScore& operator+=(const FilterScore& o);
};

// Scores `removed` against `is_person` (both one entry per beam of the original scan; beams that
// are not valid returns in `original` are not counted). Throws std::invalid_argument on size mismatch.
FilterScore ScoreFilter(const LaserScan& original, const std::vector<bool>& removed,
                        const std::vector<bool>& is_person);

}  // namespace mwf::filter
