// TfTree: chains between frames composed from tf transforms (tf_tree.hpp).
#include "hw/ros_msgs/tf_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hw/ros_msgs/conversions.hpp"

namespace mwf::ros_msgs {
namespace {

TransformStamped T(const std::string& parent, const std::string& child, const Pose2& p) {
  return TransformFromPose2(p, 1.0, parent, child);
}

TEST(TfTree, LeadingSlashesAreOneFrame) {
  EXPECT_EQ(NormalizeFrameId("/base_link"), "base_link");
  EXPECT_EQ(NormalizeFrameId("base_link"), "base_link");
  TfTree tree;
  tree.Add(T("/odom", "/base_link", {5, 5, 1}));
  tree.Add(T("base_link", "left_laser", {0.85, 0.235, 0.7348}));
  const auto m = tree.FindMount("/base_link", "left_laser");
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->pose.x, 0.85, 1e-12);
  EXPECT_NEAR(m->pose.y, 0.235, 1e-12);
  EXPECT_NEAR(m->pose.theta, 0.7348, 1e-12);
  EXPECT_EQ(m->chain, (std::vector<std::string>{"base_link", "left_laser"}));
  EXPECT_EQ(m->max_shift_m, 0.0);
  EXPECT_NEAR(m->tilt_rad, 0.0, 1e-7);
}

TEST(TfTree, ComposesMultiHopChainsAndCommonParents) {
  TfTree tree;
  const Pose2 a{0.2, 0.0, 0.5}, b{0.1, -0.3, -1.0}, c{-1.0, 2.0, 0.3};
  tree.Add(T("base_link", "mast", a));
  tree.Add(T("mast", "laser", b));
  tree.Add(T("base_link", "camera", c));
  const Pose2 want = a * b;
  const auto m = tree.FindMount("base_link", "laser");
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->pose.x, want.x, 1e-12);
  EXPECT_NEAR(m->pose.y, want.y, 1e-12);
  EXPECT_NEAR(m->pose.theta, want.theta, 1e-12);
  EXPECT_EQ(m->chain, (std::vector<std::string>{"base_link", "mast", "laser"}));
  // camera → laser goes up to base_link and down again.
  const Pose2 want2 = c.Inverse() * a * b;
  const auto m2 = tree.FindMount("camera", "laser");
  ASSERT_TRUE(m2.has_value());
  EXPECT_NEAR(m2->pose.x, want2.x, 1e-12);
  EXPECT_NEAR(m2->pose.y, want2.y, 1e-12);
  EXPECT_NEAR(m2->pose.theta, want2.theta, 1e-12);
  EXPECT_EQ(m2->chain, (std::vector<std::string>{"camera", "base_link", "mast", "laser"}));
  // The inverse direction and the frame itself.
  const auto m3 = tree.FindMount("laser", "base_link");
  ASSERT_TRUE(m3.has_value());
  EXPECT_NEAR(m3->pose.x, want.Inverse().x, 1e-12);
  EXPECT_NEAR(tree.FindMount("laser", "laser")->pose.x, 0.0, 0.0);
  EXPECT_FALSE(tree.FindMount("base_link", "elsewhere").has_value());
}

TEST(TfTree, ReportsMovingLinksAndRefusesTwoParents) {
  TfTree tree;
  tree.Add(T("base_link", "laser", {0.5, 0, 0}));
  tree.Add(T("base_link", "laser", {0.5, 0.02, 0.1}));
  const auto m = tree.FindMount("base_link", "laser");
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->max_shift_m, 0.02, 1e-12);
  EXPECT_NEAR(m->max_turn_rad, 0.1, 1e-9);
  EXPECT_EQ(m->pose.y, 0.0);  // the first transform is the mount
  tree.Add(T("other", "laser", {0, 0, 0}));
  EXPECT_THROW(tree.FindMount("base_link", "laser"), std::runtime_error);
}

TEST(TfTree, TiltIsTheAngleBetweenTheZAxes) {
  TfTree tree;
  TransformStamped t = T("base_link", "laser", {0.3, 0.1, 0});
  t.rotation = {1.0, 0.0, 0.0, 0.0};  // 180 degrees about x: an upside-down laser
  tree.Add(t);
  EXPECT_NEAR(tree.FindMount("base_link", "laser")->tilt_rad, M_PI, 1e-9);
}

}  // namespace
}  // namespace mwf::ros_msgs
