// Unit tests of the pure rolling-torque function of Eq. (3) (src_plugin/rolling_model_cdt_own_kernel.h),
// without a LIGGGHTS run.
#include <gtest/gtest.h>
#include <cmath>
#include "rolling_model_cdt_own_kernel.h"

namespace {

const double kMuR = 0.1, kFn = 2.0, kLever = 0.01, kDt = 1e-5;

TEST(Eq3RollingTorque, OpposesOwnSpinWithMagnitudeMuFnR)
{
  const double omega[3] = {3.0, -4.0, 0.0};  // |omega| = 5
  double t[3];
  const double mag = flexnet::eq3_rolling_torque(omega, kMuR, kFn, kLever, 1.0, kDt, true, t);
  EXPECT_DOUBLE_EQ(mag, kMuR * kFn * kLever);
  EXPECT_DOUBLE_EQ(t[0], -mag * 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(t[1], mag * 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(t[2], 0.0);
}

TEST(Eq3RollingTorque, IndependentOfSpinRate)
{
  const double slow[3] = {0.0, 0.0, 10.0}, fast[3] = {0.0, 0.0, 1000.0};
  double ts[3], tf[3];
  flexnet::eq3_rolling_torque(slow, kMuR, kFn, kLever, 1.0, kDt, true, ts);
  flexnet::eq3_rolling_torque(fast, kMuR, kFn, kLever, 1.0, kDt, true, tf);
  EXPECT_DOUBLE_EQ(ts[2], tf[2]);
}

TEST(Eq3RollingTorque, NoTorqueWithoutSpinCompressionOrCoefficient)
{
  const double still[3] = {0.0, 0.0, 0.0}, spin[3] = {1.0, 0.0, 0.0};
  double t[3];
  EXPECT_EQ(flexnet::eq3_rolling_torque(still, kMuR, kFn, kLever, 1.0, kDt, true, t), 0.0);
  EXPECT_EQ(flexnet::eq3_rolling_torque(spin, kMuR, -kFn, kLever, 1.0, kDt, true, t), 0.0);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(flexnet::eq3_rolling_torque(spin, 0.0, kFn, kLever, 1.0, kDt, true, t), 0.0);
}

TEST(Eq3RollingTorque, StopLimitBringsSlowSpinExactlyToRest)
{
  // I |omega| / dt = 1e-9 * 1e-3 / 1e-5 = 1e-7 N m, far below mu_r F_n r = 2e-3 N m.
  const double inertia = 1e-9;
  const double omega[3] = {0.0, 1e-3, 0.0};
  double t[3];
  const double mag = flexnet::eq3_rolling_torque(omega, kMuR, kFn, kLever, inertia, kDt, true, t);
  EXPECT_DOUBLE_EQ(mag, inertia * 1e-3 / kDt);
  // velocity Verlet changes omega by dt * M / I between force evaluations
  EXPECT_NEAR(omega[1] + kDt * t[1] / inertia, 0.0, 1e-18);
}

TEST(Eq3RollingTorque, WithoutStopLimitSlowSpinReverses)
{
  const double inertia = 1e-9;
  const double omega[3] = {0.0, 1e-3, 0.0};
  double t[3];
  flexnet::eq3_rolling_torque(omega, kMuR, kFn, kLever, inertia, kDt, false, t);
  EXPECT_DOUBLE_EQ(t[1], -kMuR * kFn * kLever);
  EXPECT_LT(omega[1] + kDt * t[1] / inertia, 0.0);
}

TEST(Eq3RollingTorque, NoSpinNoTorqueWithoutStopLimitToo)
{
  const double still[3] = {0.0, 0.0, 0.0};
  double t[3] = {1.0, 1.0, 1.0};
  EXPECT_EQ(flexnet::eq3_rolling_torque(still, kMuR, kFn, kLever, 1.0, kDt, false, t), 0.0);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[1], 0.0);
  EXPECT_EQ(t[2], 0.0);
}

TEST(Eq3RollingTorque, OneSpinStateServesEveryContact)
{
  // one particle, three contacts of different forces and levers: each gets
  // -min(mu_r F_n r, I |omega| / dt) omega / |omega|, the cap shared
  const double omega[3] = {2.0, -1.0, 2.0}, inertia = 1e-6;  // |omega| = 3, cap 0.3 N m
  const flexnet::SpinState s = flexnet::spin_state(omega, inertia, kDt, true);
  const double fns[3] = {2.0, 500.0, -1.0}, levers[3] = {0.01, 0.02, 0.01};
  const double expect_mag[3] = {kMuR * 2.0 * 0.01, inertia * 3.0 / kDt, 0.0};
  for (int c = 0; c < 3; ++c) {
    double t[3];
    const double mag = flexnet::eq3_rolling_torque(s, kMuR, fns[c], levers[c], t);
    EXPECT_NEAR(mag, expect_mag[c], 1e-15 * expect_mag[1]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t[k], -expect_mag[c] * omega[k] / 3.0, 1e-15 * expect_mag[1]);
  }
}

TEST(SphereInertia, TwoFifthsMR2)
{
  EXPECT_DOUBLE_EQ(flexnet::sphere_inertia(2.0, 0.5), 0.2);
}

}  // namespace
