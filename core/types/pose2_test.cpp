#include "core/types/pose2.hpp"

#include <gtest/gtest.h>

namespace mwf {
namespace {

TEST(Pose2, ComposeInverseIsIdentity) {
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 id = a * a.Inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Pose2, TransformMatchesHandComputed) {
  const Pose2 a{1.0, 2.0, M_PI / 2};
  const Eigen::Vector2d p = a.Transform({1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  const Pose2 b = Between(a, a * Pose2{0.5, 0.0, 0.1});
  EXPECT_NEAR(b.x, 0.5, 1e-12);
  EXPECT_NEAR(b.theta, 0.1, 1e-12);
}

TEST(Pose2, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5), -0.5, 1e-12);
  const Pose2 m = Pose2::FromMatrix(Pose2{3, 4, -1}.Matrix());
  EXPECT_NEAR(m.theta, -1, 1e-12);
}

}  // namespace
}  // namespace mwf
