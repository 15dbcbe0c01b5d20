#include "core/follow/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf::follow {
namespace {

// First-order velocity plant x' = u: a P controller drives x to the setpoint exponentially.
TEST(Pid, ProportionalStepOnIntegratorPlant) {
  Pid pid({2.0, 0.0, 0.0, -10.0, 10.0, 1.0});
  double x = 0.0;
  const double dt = 0.01;
  for (int i = 0; i < 100; ++i) x += pid.Update(1.0 - x, x, dt) * dt;  // 1 s = 2 time constants
  EXPECT_NEAR(x, 1.0 - std::exp(-2.0), 0.01);
}

// A constant disturbance leaves a P controller with a steady-state error; PI removes it.
TEST(Pid, IntegralRemovesSteadyStateError) {
  for (const double ki : {0.0, 1.0}) {
    Pid pid({2.0, ki, 0.0, -10.0, 10.0, 5.0});
    double x = 0.0;
    for (int i = 0; i < 2000; ++i) x += (pid.Update(1.0 - x, x, 0.01) - 0.5) * 0.01;
    if (ki == 0.0) EXPECT_NEAR(x, 0.75, 1e-3);  // u = 2(1 − x) = 0.5
    else EXPECT_NEAR(x, 1.0, 1e-3);
  }
}

TEST(Pid, DerivativeOnMeasurementGivesNoSetpointKick) {
  Pid pid({0.0, 0.0, 1.0, -10.0, 10.0, 1.0});
  pid.Update(0.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.Update(5.0, 0.0, 0.1), 0.0);  // error jumped, measurement did not
  EXPECT_DOUBLE_EQ(pid.Update(5.0, 0.1, 0.1), -1.0);  // -kd · dm/dt
}

TEST(Pid, AntiWindupStopsIntegratingInSaturation) {
  Pid pid({1.0, 1.0, 0.0, -1.0, 1.0, 100.0});
  for (int i = 0; i < 1000; ++i) EXPECT_LE(pid.Update(10.0, 0.0, 0.01), 1.0);
  // Output saturated from the first step: the integral never grew.
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  // When the error reverses, the output leaves saturation immediately.
  EXPECT_LT(pid.Update(-0.5, 0.0, 0.01), 0.0);
}

TEST(Pid, NonPositiveDtKeepsOutput) {
  Pid pid({1.0, 0.0, 0.0, -1.0, 1.0, 1.0});
  const double u = pid.Update(0.5, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.Update(0.9, 0.0, 0.0), u);
  EXPECT_DOUBLE_EQ(pid.Update(NAN, 0.0, 0.1), u);
}

}  // namespace
}  // namespace mwf::follow
