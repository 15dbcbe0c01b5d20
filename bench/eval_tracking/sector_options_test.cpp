#include "bench/eval_tracking/sector_options.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/config/testing/error_of.hpp"

namespace mwf::eval_tracking {
namespace {

std::string ErrorOf(const SectorOptions& o) {
  return config::testing::ErrorOf<std::runtime_error>([&] { SectorFromOptions(o); });
}

TEST(SectorOptions, RadiansDegreesAndNone) {
  EXPECT_TRUE(std::isinf(SectorFromOptions({}).first));
  SectorOptions o;
  o.min_deg = -80;
  o.max_deg = 12;
  const auto [lo, hi] = SectorFromOptions(o);
  EXPECT_NEAR(lo, -80 * M_PI / 180, 1e-15);
  EXPECT_NEAR(hi, 12 * M_PI / 180, 1e-15);
  SectorOptions r;
  r.min_rad = -1.4;
  r.max_deg = 12;  // the two forms may mix across bounds
  EXPECT_EQ(SectorFromOptions(r).first, -1.4);
}

TEST(SectorOptions, DegreesGivenAsRadiansAreRejectedWithTheDegreeForm) {
  SectorOptions o;
  o.min_rad = -80;
  o.max_rad = 12;
  const std::string e = ErrorOf(o);
  EXPECT_NE(e.find("--min-angle -80: not a bearing in radians"), std::string::npos) << e;
  EXPECT_NE(e.find("use --min-angle-deg -80"), std::string::npos) << e;
  o.min_rad = -1.0;
  EXPECT_NE(ErrorOf(o).find("--max-angle 12:"), std::string::npos) << ErrorOf(o);
}

TEST(SectorOptions, EmptySectorBothFormsAndBadDegrees) {
  SectorOptions o;
  o.min_rad = 0.5;
  o.max_rad = 0.5;
  EXPECT_NE(ErrorOf(o).find("sector is empty"), std::string::npos) << ErrorOf(o);
  SectorOptions b;
  b.min_rad = 0.1;
  b.min_deg = 5;
  EXPECT_NE(ErrorOf(b).find("--min-angle and --min-angle-deg both given"), std::string::npos) << ErrorOf(b);
  SectorOptions d;
  d.max_deg = 270;
  EXPECT_NE(ErrorOf(d).find("--max-angle-deg 270: not a bearing in degrees"), std::string::npos) << ErrorOf(d);
}

}  // namespace
}  // namespace mwf::eval_tracking
