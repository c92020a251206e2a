// Unit tests of the parallel-bond kernel (src_plugin/parallel_bond.h) against the closed-form
// expressions of Potyondy & Cundall (2004), Eqs. 12, 13 and 15, without a LIGGGHTS run.
#include <gtest/gtest.h>
#include <cmath>
#include "parallel_bond.h"

namespace {

using flexnet::ParallelBondParams;
using flexnet::ParallelBondState;
using flexnet::ParallelBondResult;

const double kR = 0.005, kL0 = 0.015, kDt = 1e-6;
const double kE = 2e11, kG = 8e10;  // steel wire

ParallelBondParams steel(double sigma_c = 0.0, double tau_c = 0.0)
{
  ParallelBondParams p = {kE / kL0, kG / kL0, 1.0, sigma_c, tau_c, 0.0, 0.0};
  return p;
}

ParallelBondState fresh()
{
  ParallelBondState s = {kL0, {0.0, 0.0, 0.0}, 0.0, {0.0, 0.0, 0.0}};
  return s;
}

const double kZero[3] = {0.0, 0.0, 0.0};

TEST(ParallelBond, SectionOfSmallerParticle)
{
  const flexnet::ParallelBondSection s = flexnet::bond_section(0.5, 0.004, 0.006);
  EXPECT_DOUBLE_EQ(s.radius, 0.002);
  EXPECT_DOUBLE_EQ(s.area, M_PI * 4e-6);
  EXPECT_DOUBLE_EQ(s.inertia, M_PI * 16e-12 / 4.0);
  EXPECT_DOUBLE_EQ(s.polar, 2.0 * s.inertia);
}

TEST(ParallelBond, AxialForceIsEAOverLTimesExtension)
{
  ParallelBondState s = fresh();
  const double stretch = 1e-6;
  const double dx[3] = {kL0 + stretch, 0.0, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, kZero, kR, kR, kDt);
  const double area = M_PI * kR * kR;
  EXPECT_NEAR(r.fn, kE * area / kL0 * stretch, 1e-9 * r.fn);
  EXPECT_DOUBLE_EQ(r.fi[0], r.fn);  // i pulled towards j
  EXPECT_DOUBLE_EQ(r.fi[1], 0.0);
  EXPECT_NEAR(r.sigma_max, kE * stretch / kL0, 1e-9 * r.sigma_max);
}

TEST(ParallelBond, ShearIncrementAndItsTorque)
{
  ParallelBondState s = fresh();
  const double v = 0.1;
  const double dx[3] = {kL0, 0.0, 0.0}, dv[3] = {0.0, v, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, dv, kZero, kZero, kR, kR, kDt);
  const double fs = kG / kL0 * M_PI * kR * kR * v * kDt;  // Eq. 12
  EXPECT_NEAR(r.fi[1], fs, 1e-12 * fs);
  // the shear force acts at the bond centre, half-way: torques arm * n x F on both particles
  EXPECT_NEAR(r.ti[2], 0.5 * kL0 * fs, 1e-12 * fs);
  EXPECT_NEAR(r.tj[2], 0.5 * kL0 * fs, 1e-12 * fs);
  EXPECT_NEAR(r.tau_max, fs / (M_PI * kR * kR), 1e-9 * r.tau_max);
}

TEST(ParallelBond, TwistingMomentIsKsJTheta)
{
  ParallelBondState s = fresh();
  const double w = 2.0;
  const double dx[3] = {kL0, 0.0, 0.0}, wj[3] = {w, 0.0, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, wj, kR, kR, kDt);
  const double polar = 0.5 * M_PI * std::pow(kR, 4);
  const double mt = kG / kL0 * polar * w * kDt;  // Eq. 13, twisting
  EXPECT_NEAR(r.ti[0], mt, 1e-12 * mt);
  EXPECT_NEAR(r.tj[0], -mt, 1e-12 * mt);
  EXPECT_NEAR(r.tau_max, mt * kR / polar, 1e-9 * r.tau_max);
}

TEST(ParallelBond, BendingMomentIsKnITheta)
{
  ParallelBondState s = fresh();
  const double w = 2.0;
  const double dx[3] = {kL0, 0.0, 0.0}, wj[3] = {0.0, 0.0, w};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, wj, kR, kR, kDt);
  const double inertia = 0.25 * M_PI * std::pow(kR, 4);
  const double mb = kE / kL0 * inertia * w * kDt;  // Eq. 13, bending
  EXPECT_NEAR(s.mb[2], mb, 1e-12 * mb);
  EXPECT_NEAR(r.sigma_max, mb * kR / inertia, 1e-9 * r.sigma_max);
}

TEST(ParallelBond, BreaksExactlyAtStrength)
{
  ParallelBondState s = fresh();
  const double dx[3] = {kL0 * 1.001, 0.0, 0.0};
  const double sigma = kE * 0.001;  // E * strain
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, kZero, kR, kR, kDt);
  EXPECT_TRUE(flexnet::parallel_bond_breaks(steel(r.sigma_max), r));
  EXPECT_FALSE(flexnet::parallel_bond_breaks(steel(r.sigma_max * (1.0 + 1e-12)), r));
  EXPECT_FALSE(flexnet::parallel_bond_breaks(steel(0.0, 0.0), r));  // unbreakable
  EXPECT_NEAR(r.sigma_max, sigma, 1e-9 * sigma);
  EXPECT_FALSE(flexnet::parallel_bond_breaks(steel(0.0, r.tau_max + 1.0), r));
}

TEST(ParallelBond, ShearForceFollowsRotatingBond)
{
  // A stored shear force keeps its magnitude and turns to stay normal to the bond axis.
  double fs[3] = {0.0, 3.0, 0.0};
  const double n[3] = {std::sqrt(0.5), std::sqrt(0.5), 0.0};
  flexnet::keep_normal_to(fs, n);
  EXPECT_NEAR(flexnet::dot3(fs, n), 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(flexnet::dot3(fs, fs)), 3.0, 1e-15);
}

TEST(ParallelBond, RigidRotationOfBothParticlesBuildsNoShear)
{
  // Both particles turning with the pair about z (j moving at w*L along y) is a rigid motion.
  ParallelBondState s = fresh();
  const double w = 5.0;
  const double dx[3] = {kL0, 0.0, 0.0}, dv[3] = {0.0, w * kL0, 0.0}, om[3] = {0.0, 0.0, w};
  flexnet::parallel_bond_step(steel(), s, dx, dv, om, om, kR, kR, kDt);
  EXPECT_NEAR(s.fs[1], 0.0, 1e-20);
  EXPECT_NEAR(s.mb[2], 0.0, 1e-20);
}

TEST(ParallelBond, CriticalTimeStep)
{
  const double m = 7650.0 * 4.0 / 3.0 * M_PI * std::pow(kR, 3);
  const double ip = 0.4 * m * kR * kR;
  const double dt = flexnet::parallel_bond_critical_dt(steel(), kR, kR, m, ip);
  const double axial = std::sqrt(m / (kE / kL0 * M_PI * kR * kR));
  const double bending = std::sqrt(ip / (kE / kL0 * 0.25 * M_PI * std::pow(kR, 4)));
  EXPECT_DOUBLE_EQ(dt, std::min(axial, bending));
  EXPECT_LT(dt, 2e-6);  // the estimate for a steel net: well below sqrt(m/k) ~ 2e-6 s
}

}  // namespace
