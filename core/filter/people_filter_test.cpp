#include "core/filter/people_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/config/testing/round_trip.hpp"

namespace mwf::filter {
namespace {

// Five beams at -90°, -45°, 0°, 45°, 90°: points (0,-1), (.707,-.707), (2,0), (.707,.707), none.
LaserScan HandMadeScan() {
  LaserScan s;
  s.angle_min = -M_PI / 2;
  s.angle_increment = M_PI / 4;
  s.angle_max = M_PI / 2;
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges = {1.0f, 1.0f, 2.0f, 1.0f, std::numeric_limits<float>::infinity()};
  s.intensities = {5, 5, 5, 5, 5};
  return s;
}

PersonTrack At(double x, double y) {
  PersonTrack p;
  p.position = {x, y};
  return p;
}

TEST(PeopleFilter, RemovesPointsWithinZetaOfPeopleAndKeepsTheRest) {
  const LaserScan scan = HandMadeScan();
  // The scan frame sits at (1, 0) in odom: a person at odom (3.34, 0) is 0.34 m from beam 2;
  // one at odom (1.707, -0.35) is 0.357 m from beam 1 (kept: just beyond ζ).
  const FilterResult r =
      FilterScan(scan, FilterConfig{}, {At(3.34, 0.0), At(1.0 + std::sqrt(0.5), -std::sqrt(0.5) + 0.357)}, {},
                 Pose2{1.0, 0.0, 0.0});
  EXPECT_EQ(r.removed, (std::vector<bool>{false, false, true, false, false}));
  ASSERT_EQ(r.scan.size(), scan.size());
  EXPECT_EQ(r.scan.angle_min, scan.angle_min);
  EXPECT_EQ(r.scan.angle_increment, scan.angle_increment);
  EXPECT_TRUE(std::isnan(r.scan.ranges[2]));
  EXPECT_FALSE(r.scan.IsValid(2));
  EXPECT_EQ(r.scan.intensities[2], 0.0f);
  for (std::size_t i : {0u, 1u, 3u}) EXPECT_EQ(r.scan.ranges[i], scan.ranges[i]);
  EXPECT_TRUE(std::isinf(r.scan.ranges[4]));  // an existing no-return stays as it was
}

TEST(PeopleFilter, RotatedScanFrame) {
  // Scan frame rotated +90° in odom: the beam at 0° points along odom +y.
  const LaserScan scan = HandMadeScan();
  const FilterResult r = FilterScan(scan, FilterConfig{}, {At(0.0, 2.2)}, {}, Pose2{0.0, 0.0, M_PI / 2});
  EXPECT_EQ(r.removed, (std::vector<bool>{false, false, true, false, false}));
}

TEST(PeopleFilter, ModesChooseCentres) {
  const LaserScan scan = HandMadeScan();
  const std::vector<PersonTrack> people = {At(2.0, 0.0)};
  const std::vector<Eigen::Vector2d> legs = {{0.0, 1.05}};
  FilterConfig c;
  c.mode = FilterMode::kPeople;
  EXPECT_EQ(FilterScan(scan, c, people, legs, {}).removed, (std::vector<bool>{0, 0, 1, 0, 0}));
  c.mode = FilterMode::kLegs;
  EXPECT_EQ(FilterScan(scan, c, people, legs, {}).removed, (std::vector<bool>{0, 0, 0, 0, 0}));
  c.zeta_m = 0.8;  // (0.707, 0.707) is 0.79 m from the leg
  EXPECT_EQ(FilterScan(scan, c, people, legs, {}).removed, (std::vector<bool>{0, 0, 0, 1, 0}));
  c.mode = FilterMode::kPeopleAndLegs;
  EXPECT_EQ(FilterScan(scan, c, people, legs, {}).removed, (std::vector<bool>{0, 0, 1, 1, 0}));
}

TEST(PeopleFilter, NoTracksOrNanTracksChangeNothing) {
  const LaserScan scan = HandMadeScan();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FilterResult r = FilterScan(scan, FilterConfig{}, {At(nan, nan)}, {}, {});
  EXPECT_EQ(r.removed, std::vector<bool>(5, false));
  EXPECT_EQ(r.scan.ranges[2], 2.0f);
  EXPECT_THROW(RemoveBeams(scan, {true}), std::invalid_argument);
}

TEST(PeopleFilter, ScoreCountsValidBeamsOnly) {
  const LaserScan scan = HandMadeScan();
  const std::vector<bool> removed = {true, true, false, false, true};
  const std::vector<bool> truth = {true, false, true, false, true};  // beam 4 is invalid: not counted
  const FilterScore s = ScoreFilter(scan, removed, truth);
  EXPECT_EQ(s.true_positives, 1u);
  EXPECT_EQ(s.false_positives, 1u);
  EXPECT_EQ(s.false_negatives, 1u);
  EXPECT_EQ(s.true_negatives, 1u);
  EXPECT_DOUBLE_EQ(s.Precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.Recall(), 0.5);
  FilterScore sum = s;
  sum += s;
  EXPECT_EQ(sum.true_positives, 2u);
  EXPECT_DOUBLE_EQ(FilterScore{}.Precision(), 1.0);
  EXPECT_THROW(ScoreFilter(scan, removed, {true}), std::invalid_argument);
}

TEST(PeopleFilter, LoadsConfig) {
  const config::Document d = config::LoadString("zeta_m: 0.5\nmode: legs\n", "f.yaml");
  config::MapReader r(d.root, d.file);
  const FilterConfig c = LoadFilterConfig(r);
  EXPECT_EQ(c.zeta_m, 0.5);
  EXPECT_EQ(c.mode, FilterMode::kLegs);
  const config::Document bad = config::LoadString("mode: everyone\n", "f.yaml");
  config::MapReader rb(bad.root, bad.file);
  EXPECT_THROW(LoadFilterConfig(rb), config::ConfigError);
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(PeopleFilter, WritesTheConfigKeysItReads) {
  FilterConfig changed;
  changed.zeta_m = 0.45;
  changed.mode = FilterMode::kPeopleAndLegs;
  for (const FilterConfig& c : {FilterConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    EXPECT_TRUE(config::testing::ReloadAsText(n, LoadFilterConfig) == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::filter
