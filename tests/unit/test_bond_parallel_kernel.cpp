// Unit tests of the parallel-bond kernel (src_plugin/bond_parallel_kernel.h) against the closed-form
// expressions of Potyondy & Cundall (2004), Eqs. 12, 13 and 15, without a LIGGGHTS run.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>
#include "bond_parallel_kernel.h"
#include "vec3.h"

namespace {

using flexnet::ParallelBondParams;
using flexnet::ParallelBondResult;
using flexnet::ParallelBondState;

const double kR = 0.005, kL0 = 0.015, kDt = 1e-6;
const double kE = 2e11, kG = 8e10;  // steel wire

ParallelBondParams steel(double sigma_c = 0.0, double tau_c = 0.0)
{
  ParallelBondParams p = {kE / kL0, kG / kL0, 1.0, sigma_c, tau_c, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  return p;
}

ParallelBondState fresh()
{
  ParallelBondState s = {kL0, {0.0, 0.0, 0.0}, 0.0, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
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

TEST(ParallelBond, ShearForceAndMomentFollowTheRotatingBond)
{
  // Vectors normal to the old axis turn with the bond: normal to the new axis, same length.
  // dt = 0: the step only rotates the stored state into the bond's new frame.
  ParallelBondState s = fresh();
  s.fs[1] = 3.0;
  s.mb[1] = 1.0;
  s.mb[2] = 2.0;
  s.n[0] = 1.0;  // stored for the axis a = x
  const double b[3] = {std::sqrt(0.5), std::sqrt(0.5), 0.0};
  const double dx[3] = {kL0 * b[0], kL0 * b[1], 0.0};
  flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, kZero, kR, kR, 0.0);
  EXPECT_NEAR(flexnet::dot3(s.fs, b), 0.0, 1e-15);
  EXPECT_NEAR(flexnet::dot3(s.mb, b), 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(flexnet::dot3(s.fs, s.fs)), 3.0, 1e-15);
  EXPECT_NEAR(std::sqrt(flexnet::dot3(s.mb, s.mb)), std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(s.mb[2], 2.0, 1e-15);  // the part along the rotation axis (z) is untouched
  EXPECT_NEAR(s.n[0], b[0], 1e-15);  // and the state now remembers the new axis
}

// 13 bonds (vector lanes plus a remainder) of different lengths, radii, motions and damping
// in one batch: every result and state equal to the bond's own step, bit for bit, so that
// the fix's batches of any size (any number of MPI ranks) advance a bond identically.
void check_batch_against_single_bonds(int stride)
{
  using namespace flexnet::work_column;
  const int n = 13;
  std::vector<double> bonds(flexnet::bond_column::COUNT * stride, 0.0);
  std::vector<double> work(flexnet::work_column::COUNT * stride, 0.0);
  std::vector<ParallelBondState> alone(n);
  std::vector<ParallelBondResult> expect(n);
  for (int e = 0; e < n; ++e) {
    ParallelBondParams p = steel(1e8, 1e8);
    p.damp_n = 0.1 * e;
    p.damp_t = 0.2 * e;
    p.damp_r = 1e-4 * e;
    const double ri = kR * (1.0 + 0.05 * (e % 3)), rj = kR;
    ParallelBondState s = fresh();
    s.fs[1] = 0.3 * e;
    s.mb[2] = 1e-3 * e;
    s.mt = -2e-4 * e;
    s.n[0] = e % 2 ? 1.0 : 0.0;
    const double dx[3] = {kL0 + 1e-6 * e, 1e-5 * (e % 4), -2e-6 * e};
    const double dv[3] = {0.01 * e, -0.02, 0.003 * e};
    const double wi[3] = {0.5, -0.1 * e, 2.0}, wj[3] = {-0.3 * e, 0.7, 0.0};
    flexnet::bond_batch_set_constants(&bonds[0], stride, e, p, ri, rj);
    flexnet::bond_batch_set_state(&bonds[0], stride, e, s);
    for (int k = 0; k < 3; ++k) {
      work[(DX + k) * stride + e] = dx[k];
      work[(DV + k) * stride + e] = dv[k];
      work[(WI + k) * stride + e] = wi[k];
      work[(WJ + k) * stride + e] = wj[k];
    }
    alone[e] = s;
    expect[e] = flexnet::parallel_bond_step(p, alone[e], dx, dv, wi, wj, ri, rj, kDt);
  }
  flexnet::parallel_bond_batch(n, stride, &bonds[0], &work[0], kDt, true);
  for (int e = 0; e < n; ++e) {
    ParallelBondState s;
    flexnet::bond_batch_get_state(&bonds[0], stride, e, s);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(work[(FI + k) * stride + e], expect[e].fi[k]);
      EXPECT_EQ(work[(TI + k) * stride + e], expect[e].ti[k]);
      EXPECT_EQ(work[(TJ + k) * stride + e], expect[e].tj[k]);
      EXPECT_EQ(s.fs[k], alone[e].fs[k]);
      EXPECT_EQ(s.mb[k], alone[e].mb[k]);
      EXPECT_EQ(s.n[k], alone[e].n[k]);
    }
    EXPECT_EQ(s.mt, alone[e].mt);
    EXPECT_EQ(work[FN * stride + e], expect[e].fn);
    EXPECT_EQ(work[SIGMA * stride + e], expect[e].sigma_max);
    EXPECT_EQ(work[TAU * stride + e], expect[e].tau_max);
    EXPECT_GT(expect[e].sigma_max, 0.0);
  }
}

TEST(ParallelBond, BatchGivesEachBondWhatItGetsAlone)
{
  check_batch_against_single_bonds(16);
}

TEST(ParallelBond, BatchOfTheFixsBlockStrideGivesEachBondWhatItGetsAlone)
{
  // the loop compiled for the fix's stride (kBondBlock) does the same arithmetic
  check_batch_against_single_bonds(flexnet::kBondBlock);
}

TEST(ParallelBond, BatchStressesEqualTheStressesOfTheStoredState)
{
  // The breakage test (batch) and the fix's reported maxima (parallel_bond_stresses) agree.
  ParallelBondState s = fresh();
  s.fs[2] = 4.0;
  s.mt = 0.01;
  s.mb[1] = 0.02;
  const double dx[3] = {kL0 + 2e-6, 0.0, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, kZero, kZero, kZero, kR, kR, 0.0);
  double fn, sigma, tau;
  flexnet::parallel_bond_stresses(steel(), s, flexnet::bond_section(1.0, kR, kR), kL0 + 2e-6, fn, sigma, tau);
  EXPECT_EQ(r.fn, fn);
  EXPECT_EQ(r.sigma_max, sigma);
  EXPECT_EQ(r.tau_max, tau);
}

TEST(ParallelBond, ShearForceTurnsWithTheBondOverManySteps)
{
  // A bond turning rigidly (both particles spinning with it) keeps its stored shear force
  // normal to the axis and of the same length after a quarter turn in 1000 steps.
  ParallelBondState s = fresh();
  s.fs[1] = 2.0;
  s.n[0] = 1.0;  // the axis it was stored for
  const int nsteps = 1000;
  const double w = 0.5 * M_PI / (nsteps * kDt), om[3] = {0.0, 0.0, w};
  for (int step = 1; step <= nsteps; ++step) {
    const double phi = w * kDt * step;
    const double dx[3] = {kL0 * std::cos(phi), kL0 * std::sin(phi), 0.0};
    const double dv[3] = {-w * dx[1], w * dx[0], 0.0};
    flexnet::parallel_bond_step(steel(), s, dx, dv, om, om, kR, kR, kDt);
  }
  EXPECT_NEAR(s.fs[0], -2.0, 1e-9);  // the axis now points along y
  EXPECT_NEAR(s.fs[1], 0.0, 1e-9);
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

TEST(ParallelBond, SetupEvaluationLeavesTheStateAlone)
{
  // dt = 0 (a run's setup): forces from the stored state, no increment from the velocities.
  ParallelBondState s = fresh();
  s.fs[1] = 2.0;
  const double dx[3] = {kL0, 0.0, 0.0}, dv[3] = {0.0, 1.0, 0.0}, wj[3] = {0.0, 3.0, 4.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(steel(), s, dx, dv, kZero, wj, kR, kR, 0.0);
  EXPECT_DOUBLE_EQ(s.fs[1], 2.0);
  EXPECT_DOUBLE_EQ(s.mb[2], 0.0);
  EXPECT_DOUBLE_EQ(r.fi[1], 2.0);
}

TEST(ParallelBond, DampingOpposesRelativeMotion)
{
  ParallelBondParams p = steel();
  p.damp_n = 3.0;
  p.damp_t = 5.0;
  p.damp_r = 7.0;
  ParallelBondState s = fresh();
  const double dx[3] = {kL0, 0.0, 0.0}, dv[3] = {0.2, 0.1, 0.0}, wj[3] = {0.5, 0.0, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(p, s, dx, dv, kZero, wj, kR, kR, 0.0);
  // j moving away along x and sideways along y drags i with it; the twist rate drags i's spin
  EXPECT_DOUBLE_EQ(r.fi[0], 3.0 * 0.2);
  EXPECT_DOUBLE_EQ(r.fi[1], 5.0 * 0.1);
  EXPECT_DOUBLE_EQ(r.ti[0], 7.0 * 0.5);
  EXPECT_DOUBLE_EQ(r.tj[0], -7.0 * 0.5);
}

TEST(ParallelBond, StressesOfTheStoredState)
{
  ParallelBondState s = fresh();
  s.fs[2] = 4.0;
  s.mt = 0.01;
  s.mb[1] = 0.02;
  const flexnet::ParallelBondSection sec = flexnet::bond_section(1.0, kR, kR);
  double fn, sigma, tau;
  flexnet::parallel_bond_stresses(steel(), s, sec, kL0 + 1e-6, fn, sigma, tau);
  EXPECT_NEAR(fn, kE / kL0 * sec.area * 1e-6, 1e-9 * fn);
  EXPECT_NEAR(sigma, fn / sec.area + 0.02 * kR / sec.inertia, 1e-9 * sigma);  // Eq. 15
  EXPECT_NEAR(tau, 4.0 / sec.area + 0.01 * kR / sec.polar, 1e-9 * tau);
}

// The bond's response over one step to a small motion of its two particles (displacements
// u = v dt, rotations theta = omega dt, or for damping the velocities themselves) against the
// linearised bond: the forces and moments on the particles are -K_b (u_i, theta_i, u_j,
// theta_j) to first order. A bond along a general direction between unequal particles.
void expect_linear_action_matches_the_bond(const ParallelBondParams &p, bool damping)
{
  const double ri = 0.005, rj = 0.004, dt = damping ? 1e-12 : 1e-6;
  const double n[3] = {1.0 / 3.0, 2.0 / 3.0, -2.0 / 3.0};
  const double vel[12] = {1e-3, -2e-3, 0.5e-3, 0.3, -0.1, 0.2, -1e-3, 0.7e-3, 2e-3, -0.2, 0.4, 0.1};
  const double *vi = vel, *wi = vel + 3, *vj = vel + 6, *wj = vel + 9;
  double dx[3], dv[3], in[12], out[12];
  for (int k = 0; k < 3; ++k) {
    dx[k] = kL0 * n[k] + (vj[k] - vi[k]) * dt;
    dv[k] = vj[k] - vi[k];
  }
  for (int k = 0; k < 12; ++k) in[k] = damping ? vel[k] : vel[k] * dt;
  ParallelBondState s = fresh();
  const ParallelBondResult r = flexnet::parallel_bond_step(p, s, dx, dv, wi, wj, ri, rj, dt);
  const flexnet::ParallelBondModes modes =
      damping ? flexnet::parallel_bond_damping(p) : flexnet::parallel_bond_stiffness(p, ri, rj);
  const double arm_i = flexnet::bond_arm_i(kL0, ri, rj);
  flexnet::parallel_bond_linear_action(modes, n, arm_i, kL0 - arm_i, in, out);
  double scale = 0.0;
  for (int k = 0; k < 12; ++k) scale = std::max(scale, std::fabs(out[k]));
  ASSERT_GT(scale, 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.fi[k], -out[k], 1e-5 * scale) << k;
    EXPECT_NEAR(r.ti[k], -out[3 + k], 1e-5 * scale) << k;
    EXPECT_NEAR(-r.fi[k], -out[6 + k], 1e-5 * scale) << k;
    EXPECT_NEAR(r.tj[k], -out[9 + k], 1e-5 * scale) << k;
  }
}

TEST(ParallelBond, LinearActionIsTheBondsResponseToASmallMotion)
{
  expect_linear_action_matches_the_bond(steel(), false);
}

TEST(ParallelBond, LinearDampingActionIsTheBondsDampingForce)
{
  ParallelBondParams p = steel();
  p.kn = p.ks = 0.0;
  p.damp_n = 3.0;
  p.damp_t = 2.0;
  p.damp_r = 1e-4;
  expect_linear_action_matches_the_bond(p, true);
}

TEST(ParallelBond, LinearActionIsSymmetricAndVanishesForRigidMotions)
{
  const flexnet::ParallelBondModes k = flexnet::parallel_bond_stiffness(steel(), kR, kR);
  const double n[3] = {0.0, 0.6, 0.8}, a = 0.5 * kL0;
  // a rigid rotation omega about the origin (particles at 0 and L0 n) and a translation
  const double omega[3] = {0.3, -0.2, 0.5}, shift[3] = {1.0, 2.0, -1.0};
  double xj[3], in[12], out[12];
  for (int c = 0; c < 3; ++c) xj[c] = kL0 * n[c];
  double turn[3];
  flexnet::cross3(omega, xj, turn);
  for (int c = 0; c < 3; ++c) {
    in[c] = shift[c];
    in[3 + c] = omega[c];
    in[6 + c] = shift[c] + turn[c];
    in[9 + c] = omega[c];
  }
  flexnet::parallel_bond_linear_action(k, n, a, a, in, out);
  for (int c = 0; c < 12; ++c) EXPECT_NEAR(out[c], 0.0, 1e-12 * k.axial) << c;
  // b . (K c) = c . (K b) for two arbitrary motions
  double b[12], d[12], kb[12], kd[12];
  for (int c = 0; c < 12; ++c) {
    b[c] = std::sin(1.0 + c);
    d[c] = std::cos(2.0 * c);
  }
  flexnet::parallel_bond_linear_action(k, n, a, a, b, kb);
  flexnet::parallel_bond_linear_action(k, n, a, a, d, kd);
  double bkd = 0.0, dkb = 0.0;
  for (int c = 0; c < 12; ++c) {
    bkd += b[c] * kd[c];
    dkb += d[c] * kb[c];
  }
  EXPECT_NEAR(bkd, dkb, 1e-12 * std::fabs(bkd));
}

TEST(ParallelBond, DampingShortensTheCriticalTimeStep)
{
  // velocity Verlet on m x'' + c x' + k x = 0: dt_c = 2/omega (sqrt(1 + zeta^2) - zeta)
  EXPECT_DOUBLE_EQ(flexnet::damped_critical_dt(1.0, 4.0, 0.0), 1.0);
  const double zeta = 0.5, omega = 2.0;
  EXPECT_NEAR(flexnet::damped_critical_dt(1.0, 4.0, 2.0 * zeta * omega), 2.0 / omega * (std::sqrt(1.25) - 0.5), 1e-15);
}

TEST(ParallelBond, SubstepCountKeepsTheInnerStepBelowTheLimit)
{
  // fewest n with dt / n <= fraction * dt_c
  EXPECT_EQ(flexnet::substep_count(1e-6, 2e-6, 0.8), 1);
  EXPECT_EQ(flexnet::substep_count(1.6e-6, 2e-6, 0.8), 1);  // exactly at the limit
  EXPECT_EQ(flexnet::substep_count(1.7e-6, 2e-6, 0.8), 2);
  EXPECT_EQ(flexnet::substep_count(1e-5, 6.3e-7, 0.8), 20);  // 1e-5 / 20 = 5e-7 <= 5.04e-7
  for (int k = 1; k < 200; ++k) {
    const double dt = 1e-5, dtc = dt / (0.8 * k);  // dt / k is the limit itself, up to rounding
    const int n = flexnet::substep_count(dt, dtc, 0.8);
    EXPECT_LE(dt / n, 0.8 * dtc);
    EXPECT_GT(dt / (n - 1), 0.8 * dtc * (1 - 1e-12)) << "n = " << n << " is not the fewest";
    EXPECT_LE(n, k + 1);
  }
}

// A slack bond (a cable) carries no compression, neither elastic nor damped, and in tension
// is the plain bond to the bit.
TEST(ParallelBond, SlackBondCarriesNoCompression)
{
  ParallelBondParams cable = steel();
  cable.slack = 1.0;
  cable.damp_n = 3.0;
  ParallelBondParams bar = steel();
  bar.damp_n = 3.0;
  const double shorter[3] = {kL0 - 1e-6, 0.0, 0.0}, longer[3] = {kL0 + 1e-6, 0.0, 0.0};
  const double closing[3] = {-0.01, 0.0, 0.0};
  ParallelBondState s1 = fresh(), s2 = fresh(), s3 = fresh(), s4 = fresh();
  const ParallelBondResult c = flexnet::parallel_bond_step(cable, s1, shorter, closing, kZero, kZero, kR, kR, kDt);
  const ParallelBondResult b = flexnet::parallel_bond_step(bar, s2, shorter, closing, kZero, kZero, kR, kR, kDt);
  EXPECT_EQ(c.fn, 0.0);
  EXPECT_EQ(c.fi[0], 0.0);
  EXPECT_LT(b.fn, 0.0);  // the bar pushes back
  const ParallelBondResult ct = flexnet::parallel_bond_step(cable, s3, longer, closing, kZero, kZero, kR, kR, kDt);
  const ParallelBondResult bt = flexnet::parallel_bond_step(bar, s4, longer, closing, kZero, kZero, kR, kR, kDt);
  EXPECT_EQ(ct.fn, bt.fn);
  EXPECT_EQ(ct.fi[0], bt.fi[0]);
  EXPECT_GT(ct.fn, 0.0);
}

// A pin (hinge 1) passes the shear force at the bond centre but no bending or twisting moment.
TEST(ParallelBond, PinCarriesNoMoment)
{
  ParallelBondParams pin = steel();
  pin.hinge = 1.0;
  ParallelBondState s = fresh();
  const double dx[3] = {kL0, 0.0, 0.0}, wj[3] = {3.0, 2.0, 1.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(pin, s, dx, kZero, kZero, wj, kR, kR, kDt);
  EXPECT_EQ(s.mt, 0.0);
  EXPECT_EQ(s.mb[0], 0.0);
  EXPECT_EQ(s.mb[1], 0.0);
  EXPECT_EQ(s.mb[2], 0.0);
  // j's spin about y and z moves its side of the bond centre: the shear spring answers, and its
  // torque on both particles is arm * n x F, the same on each (no moment of the bond's own)
  EXPECT_NE(r.fi[1], 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.ti[k], r.tj[k], 1e-15);
}

// A bond's radius given as a wire's (R = D/2) sets its section whatever the particles' size.
TEST(ParallelBond, WireRadiusSetsTheSection)
{
  ParallelBondParams wire = steel();
  wire.wire_radius = 0.00125;
  const flexnet::ParallelBondSection sec = flexnet::bond_section(wire, kR, kR);
  EXPECT_EQ(sec.radius, 0.00125);
  ParallelBondState s = fresh();
  const double dx[3] = {kL0 + 1e-6, 0.0, 0.0};
  const ParallelBondResult r = flexnet::parallel_bond_step(wire, s, dx, kZero, kZero, kZero, kR, kR, kDt);
  EXPECT_NEAR(r.fn, kE / kL0 * M_PI * 0.00125 * 0.00125 * 1e-6, 1e-9 * r.fn);
  EXPECT_NEAR(r.sigma_max, kE * 1e-6 / kL0, 1e-9 * r.sigma_max);  // stress is the wire's
}

// 'breaks axial': a wire that yields in bending breaks by its axial stress alone.
TEST(ParallelBond, AxialBreakLeavesBendingOutOfSigma)
{
  ParallelBondParams peripheral = steel(), axial = steel();
  axial.axial_break = 1.0;
  ParallelBondState s1 = fresh(), s2 = fresh();
  const double dx[3] = {kL0 + 1e-6, 0.0, 0.0}, wj[3] = {0.0, 5.0, 0.0};
  const ParallelBondResult a = flexnet::parallel_bond_step(peripheral, s1, dx, kZero, kZero, wj, kR, kR, kDt);
  const ParallelBondResult b = flexnet::parallel_bond_step(axial, s2, dx, kZero, kZero, wj, kR, kR, kDt);
  const double area = M_PI * kR * kR;
  EXPECT_NEAR(b.sigma_max, b.fn / area, 1e-9 * b.sigma_max);
  EXPECT_GT(a.sigma_max, b.sigma_max * 1.01);  // the bending stress of Eq. 15 on top
  EXPECT_EQ(a.fi[0], b.fi[0]);                 // the forces are the same
}

}  // namespace
