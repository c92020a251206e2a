// Unit tests of the net's sub-step loop (src_plugin/bond_parallel_substep_kernel.h): velocity Verlet under a
// constant force against the closed-form uniform acceleration, under a force growing linearly
// in time (the linear coupling's) against its exact impulse, and the vector loop against the
// same arithmetic one atom at a time, bit for bit; the re-evaluated contacts of 'coupling
// contact' against their law written out, and a particle on a spring pressed by a moving grain
// over many steps against the same system in very small steps.
#include <gtest/gtest.h>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <random>
#include <vector>
#include "bond_parallel_substep_kernel.h"

namespace {

// The first sub-step's opening as fix bond/parallel takes it: each atom's kick factors (h / m,
// h / I), the half kick with the forces f and torques t at the step's start, the drift.
void open_substeps(double h, double m, double inertia, const double f[3], const double t[3], double kick_v[3],
                   double kick_w[3], double x[3], double v[3], double w[3])
{
  for (int k = 0; k < 3; ++k) {
    kick_v[k] = h / m;
    kick_w[k] = h / inertia;
    v[k] += 0.5 * kick_v[k] * f[k];
    w[k] += 0.5 * kick_w[k] * t[k];
    x[k] += h * v[k];
  }
}

// n sub-steps of h as fix bond/parallel takes them: the first half kick and drift, the
// kick-drift of the sub-steps after the first, the last half kick. With a constant force
// velocity Verlet is exact: x = x0 + v0 t + a t^2 / 2, v = v0 + a t.
TEST(NetKernels, ConstantForceIsUniformAcceleration)
{
  const double m = 4.0e-3, inertia = 4.0e-8, h = 5.0e-7;  // a 10 mm steel net particle
  const int nsub = 20;
  const double held_f[3] = {0.3, -1.2, 39.24}, held_t[3] = {1e-4, 0.0, -2e-4};
  const double zero[3] = {0.0, 0.0, 0.0};
  double x[3] = {6.5, 0.1, 0.7}, v[3] = {-0.4, 0.2, 2.5}, w[3] = {3.0, -1.0, 0.5};
  const double x0[3] = {x[0], x[1], x[2]}, v0[3] = {v[0], v[1], v[2]}, w0[3] = {w[0], w[1], w[2]};
  double kick_v[3], kick_w[3];
  open_substeps(h, m, inertia, held_f, held_t, kick_v, kick_w, x, v, w);
  for (int sub = 1; sub < nsub; ++sub)
    flexnet::substep_kick_drift(3, h, kick_v, kick_w, held_f, held_t, zero, zero, sub, zero, zero, x, v, w);
  for (int k = 0; k < 3; ++k) {
    v[k] += 0.5 * kick_v[k] * held_f[k];
    w[k] += 0.5 * kick_w[k] * held_t[k];
  }
  const double t = nsub * h;
  for (int k = 0; k < 3; ++k) {
    const double a = held_f[k] / m, alpha = held_t[k] / inertia;
    EXPECT_NEAR(x[k], x0[k] + v0[k] * t + 0.5 * a * t * t, 1e-14 * (1.0 + std::fabs(x0[k])));
    EXPECT_NEAR(v[k], v0[k] + a * t, 1e-12 * (1.0 + std::fabs(a * t)));
    EXPECT_NEAR(w[k], w0[k] + alpha * t, 1e-12 * (1.0 + std::fabs(alpha * t)));
  }
}

// A force F0 + r t over one step of nsub sub-steps, given as its value at the step's start and
// its change per sub-step, r h, the last half kick taking its value at the step's end (as the
// step's end forces are): the trapezoidal kicks integrate a linear force exactly, so the
// velocity is v0 + (F0 t + r t^2 / 2) / m to round-off; each drift, which sees the force at
// its sub-step's start only, falls r h^3 / (6 m) short, so the position is x0 + v0 t +
// (F0 t^2 / 2 + r t^3 / 6) / m - t h^2 r / (6 m).
TEST(NetKernels, LinearForceIsIntegratedExactlyInVelocity)
{
  const double m = 4.0e-3, inertia = 4.0e-8, h = 6.9e-7;
  const int nsub = 29;
  const double f0[3] = {0.3, -1.2, 39.24}, rate[3] = {2e5, -4e4, -1.5e6};  // N, N/s
  const double t0_[3] = {1e-4, 0.0, -2e-4}, trate[3] = {3.0, -1.0, 0.5};   // N m, N m/s
  double df[3], dt_[3], kick_v[3], kick_w[3];
  double x[3] = {6.5, 0.1, 0.7}, v[3] = {-0.4, 0.2, 2.5}, w[3] = {3.0, -1.0, 0.5};
  const double x0[3] = {x[0], x[1], x[2]}, v0[3] = {v[0], v[1], v[2]}, w0[3] = {w[0], w[1], w[2]};
  const double zero[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    df[k] = rate[k] * h;
    dt_[k] = trate[k] * h;
  }
  open_substeps(h, m, inertia, f0, t0_, kick_v, kick_w, x, v, w);
  for (int sub = 1; sub < nsub; ++sub)
    flexnet::substep_kick_drift(3, h, kick_v, kick_w, f0, t0_, df, dt_, sub, zero, zero, x, v, w);
  const double t = nsub * h;
  for (int k = 0; k < 3; ++k) {
    v[k] += 0.5 * kick_v[k] * (f0[k] + rate[k] * t);
    w[k] += 0.5 * kick_w[k] * (t0_[k] + trate[k] * t);
  }
  for (int k = 0; k < 3; ++k) {
    const double dv = (f0[k] * t + 0.5 * rate[k] * t * t) / m;
    const double dw = (t0_[k] * t + 0.5 * trate[k] * t * t) / inertia;
    EXPECT_NEAR(v[k], v0[k] + dv, 1e-12 * (1.0 + std::fabs(dv)));
    EXPECT_NEAR(w[k], w0[k] + dw, 1e-12 * (1.0 + std::fabs(dw)));
    const double exact = x0[k] + v0[k] * t + (0.5 * f0[k] * t * t + rate[k] * t * t * t / 6.0) / m;
    EXPECT_NEAR(x[k], exact - t * h * h * rate[k] / (6.0 * m), 1e-13 * (1.0 + std::fabs(x0[k])));
  }
}

// 37 atoms (111 values: the vector loop's remainder too) with random data: the result of each
// value is the bits of the formula evaluated by itself.
TEST(NetKernels, VectorLoopGivesTheScalarBits)
{
  const int n = 111;
  const double h = 5.0e-7;
  std::mt19937_64 gen(15485863);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int sub = 7;
  std::vector<double> kv(n), kw(n), hf(n), ht(n), rf(n), rt(n), bf(n), bt(n), x(n), v(n), w(n);
  for (int j = 0; j < n; ++j) {
    kv[j] = 1e-4 * (1.5 + u(gen));
    kw[j] = 10.0 * (1.5 + u(gen));
    hf[j] = 40.0 * u(gen);
    ht[j] = 1e-3 * u(gen);
    rf[j] = 0.5 * u(gen);
    rt[j] = 1e-5 * u(gen);
    bf[j] = 1e3 * u(gen);
    bt[j] = 0.1 * u(gen);
    x[j] = 6.0 + u(gen);
    v[j] = 3.0 * u(gen);
    w[j] = 50.0 * u(gen);
  }
  std::vector<double> xe(x), ve(v), we(w);
  for (int j = 0; j < n; ++j) {
    volatile double sf = sub * rf[j], st = sub * rt[j];
    volatile double of = hf[j] + sf, ot = ht[j] + st;
    volatile double dv = kv[j] * (of + bf[j]), dw = kw[j] * (ot + bt[j]);
    ve[j] = ve[j] + dv;
    we[j] = we[j] + dw;
    volatile double dx = h * ve[j];
    xe[j] = xe[j] + dx;
  }
  flexnet::substep_kick_drift(n, h, &kv[0], &kw[0], &hf[0], &ht[0], &rf[0], &rt[0], sub, &bf[0], &bt[0], &x[0], &v[0],
                              &w[0]);
  EXPECT_EQ(0, std::memcmp(&x[0], &xe[0], n * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(&v[0], &ve[0], n * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(&w[0], &we[0], n * sizeof(double)));
}

// One contact along e = (0.6, 0, 0.8): the change of its force is Hertz's normal force at the
// new overlap less the old, the damping's change, and the tangential spring and damping, each
// checked against the formula written out; beyond separation the change cancels the force.
TEST(NetKernels, ContactChangeIsTheLaw)
{
  const double e[3] = {0.6, 0.0, 0.8};
  const double delta0 = 2e-4, hertz = 3e8, cn = 3.0, kt = 8.0e4, ct = 1.5;
  const double vg[3] = {0.2, -0.1, -1.0}, v0[3] = {0.05, 0.0, 0.3}, f0[3] = {500.0, 20.0, 700.0};
  std::vector<double> rec(flexnet::kContactValues);
  flexnet::make_contact_record(&rec[0], e, delta0, hertz, cn, kt, ct, vg, v0, f0);
  const double dx[3] = {1e-5, 2e-6, -3e-5}, v[3] = {0.1, 0.02, 0.1}, tau = 7e-6;
  double out[3] = {1.0, -2.0, 30.0};
  flexnet::add_contact_change(&rec[0], tau, dx, v, out);
  double u[3], dv[3], un = 0.0, dvn = 0.0;
  for (int k = 0; k < 3; ++k) {
    u[k] = dx[k] - tau * vg[k];
    dv[k] = v[k] - v0[k];
    un += e[k] * u[k];
    dvn += e[k] * dv[k];
  }
  const double delta = delta0 - un;
  ASSERT_GT(delta, 0.0);
  const double normal = hertz * (std::pow(delta, 1.5) - std::pow(delta0, 1.5)) - cn * dvn;
  const double start[3] = {1.0, -2.0, 30.0};
  for (int k = 0; k < 3; ++k) {
    const double expect = start[k] + normal * e[k] - kt * (u[k] - un * e[k]) - ct * (dv[k] - dvn * e[k]);
    EXPECT_NEAR(out[k], expect, 1e-9 * std::fabs(expect) + 1e-12);
  }
  // moved apart by more than the overlap: the contact's force is gone
  const double apart[3] = {0.6 * 3e-4, 0.0, 0.8 * 3e-4};
  double none[3] = {f0[0], f0[1], f0[2]};
  flexnet::add_contact_change(&rec[0], 0.0, apart, v0, none);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(none[k], 0.0);
}

/* A 4 g net particle on a spring (1e4 N/m, a bond) pressed down by a grain that moves at 0.5
   m/s through a Hertz contact (F = c delta^(3/2), c 2e9 N/m^1.5, no damping or friction), the
   particle starting with the grain's velocity, in contact (overlap 1e-6 m): the spring loads
   and the particle oscillates in its stiff contact. 200 steps of 2e-5 s in
   29 sub-steps as fix bond/parallel takes them (the spring in the sub-steps, as a bond; the
   contact recorded at every step's start from the exact state then) against the same system
   in one step of 1e-8 s (the reference; at 5e-9 s the error below changes by 1e-10 of the
   excursion). The contact opens at some steps' starts and closes within them, which neither
   coupling sees until the next step. 'coupling contact' follows the reference to 1e-4 of the
   particle's excursion at the end (measured 1.6e-5); holding the contact's force at its value
   at the step's start ('held') misses it by more than 0.1 (measured 0.49). */
double pressed_particle_error(bool recorded)
{
  const double m = 4.0e-3, c = 2.0e9, kb = 1.0e4, vg = -0.5, dt = 2.0e-5;
  const int nsub = 29, nsteps = 200;
  const double zero3[3] = {0.0, 0.0, 0.0};
  // the particle's top at z, the grain's bottom at s = -1e-6 m + vg t: the overlap z - s
  auto overlap = [&](double z, double t) { return z - (-1e-6 + vg * t); };
  auto contact = [&](double z, double t) {
    const double delta = overlap(z, t);
    return delta > 0.0 ? -c * delta * std::sqrt(delta) : 0.0;  // pushes the particle down
  };
  // the reference: velocity Verlet at 1e-8 s
  double zr = 0.0, vr = vg;
  const double fine = 1e-8;
  const long nfine = static_cast<long>(std::lround(nsteps * dt / fine));
  double fr = contact(zr, 0.0) - kb * zr;
  for (long n = 0; n < nfine; ++n) {
    vr += 0.5 * fine * fr / m;
    zr += fine * vr;
    fr = contact(zr, (n + 1) * fine) - kb * zr;
    vr += 0.5 * fine * fr / m;
  }
  // sub-stepped: the spring at every sub-step, the contact seen at every step's start
  const double h = dt / nsub;
  double x[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, vg}, w[3] = {0.0, 0.0, 0.0};
  double fc = contact(x[2], 0.0), kick_v[3], kick_w[3];
  double zmin = 0.0;
  for (int step = 0; step < nsteps; ++step) {
    const double t0 = step * dt;
    const double delta0 = overlap(x[2], t0);
    std::vector<double> rec(flexnet::kContactValues, 0.0);
    const double down[3] = {0.0, 0.0, -1.0}, vgrain[3] = {0.0, 0.0, vg}, f0[3] = {0.0, 0.0, fc};
    flexnet::make_contact_record(&rec[0], down, delta0, c, 0.0, 0.0, 0.0, vgrain, v, f0);
    const double x0[3] = {x[0], x[1], x[2]};
    double held[3] = {0.0, 0.0, fc};
    const double total[3] = {0.0, 0.0, fc - kb * x[2]};
    open_substeps(h, m, 1.0, total, zero3, kick_v, kick_w, x, v, w);
    for (int sub = 1; sub < nsub; ++sub) {
      if (recorded && delta0 > 0.0) {
        const double dx[3] = {x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]};
        held[2] = fc;
        flexnet::add_contact_change(&rec[0], sub * h, dx, v, held);
      }
      const double spring[3] = {0.0, 0.0, -kb * x[2]};
      flexnet::substep_kick_drift(3, h, kick_v, kick_w, held, zero3, zero3, zero3, sub, spring, zero3, x, v, w);
    }
    fc = contact(x[2], t0 + dt);
    v[2] += 0.5 * kick_v[2] * (fc - kb * x[2]);
    zmin = std::min(zmin, x[2]);
  }
  return std::fabs(x[2] - zr) / std::fabs(zmin);
}

TEST(NetKernels, RecordedContactFollowsAPressedParticle)
{
  EXPECT_LT(pressed_particle_error(true), 1e-4);
  EXPECT_GT(pressed_particle_error(false), 0.1);
}

}  // namespace
