/* ----------------------------------------------------------------------
   liggghts-flexnet: the parallel bond of Potyondy & Cundall (2004) over a
   batch of bonds (see bond_parallel_kernel.h for the model and its equations).

   The bonds of a net are independent within a step, so the loop over them
   has no dependence from one bond to the next; written over columns, the
   compiler turns it into vector instructions (two, four or eight bonds at a
   time), in a variant per instruction set with the same bits
   (vector_variants.h).
------------------------------------------------------------------------- */

#include "bond_parallel_kernel.h"

#include <cmath>
#include "vec3.h"
#include "vector_variants.h"

namespace flexnet {

void bond_batch_set_constants(double *bonds, int stride, int e, const ParallelBondParams &p, double ri, double rj)
{
  using namespace bond_column;
  const ParallelBondModes k = parallel_bond_stiffness(p, ri, rj);
  const ParallelBondSection sec = bond_section(p, ri, rj);
  double *const bond = bonds + e;
  bond[KN_A * stride] = k.axial;
  bond[KS_A * stride] = k.shear;
  bond[KN_I * stride] = k.bending;
  bond[KS_J * stride] = k.twisting;
  // the bond's centre splits the centre line in proportion to the radii
  bond[SHARE_I * stride] = ri == rj ? 0.5 : ri / (ri + rj);
  bond[DAMP_N * stride] = p.damp_n;
  bond[DAMP_T * stride] = p.damp_t;
  bond[DAMP_R * stride] = p.damp_r;
  bond[RADIUS * stride] = sec.radius;
  bond[AREA * stride] = sec.area;
  bond[INERTIA * stride] = sec.inertia;
  bond[POLAR * stride] = sec.polar;
  bond[SLACK * stride] = p.slack;
  bond[BENDING_STRESS * stride] = 1.0 - p.axial_break;
}

void bond_batch_set_state(double *bonds, int stride, int e, const ParallelBondState &s)
{
  double values[kBondStateValues];
  bond_state_to_values(s, values);
  for (int v = 0; v < kBondStateValues; ++v) bonds[bond_column::state_column(v) * stride + e] = values[v];
}

void bond_batch_get_state(const double *bonds, int stride, int e, ParallelBondState &s)
{
  double values[kBondStateValues];
  for (int v = 0; v < kBondStateValues; ++v) values[v] = bonds[bond_column::state_column(v) * stride + e];
  bond_state_from_values(values, s);
}

namespace {

/* The batch loop, for a stride known at compile time (Stride > 0: every column's address is
   then one register plus a constant, and the loop's many columns fit the registers) or given
   at run time (Stride 0). */
template <int Stride>
inline __attribute__((always_inline)) void batch_loop(int n, int stride, double *bonds, double *work, double dt,
                                                      bool with_stresses)
{
  using namespace bond_column;
  using namespace work_column;
  double *__restrict__ const d = bonds;
  double *__restrict__ const w = work;
  const int s = Stride > 0 ? Stride : stride;
#pragma GCC ivdep
  for (int e = 0; e < n; ++e) {
    // the axis n from i to j and the factor 1 / (1 + a.n) of the smallest rotation taking the
    // previous axis a to n (a is zero before the first step: then a projection onto n's plane)
    const double dx0 = w[DX * s + e], dx1 = w[(DX + 1) * s + e], dx2 = w[(DX + 2) * s + e];
    const double length = std::sqrt(dx0 * dx0 + dx1 * dx1 + dx2 * dx2);
    const double inv_length = 1.0 / length;
    const double n0 = dx0 * inv_length, n1 = dx1 * inv_length, n2 = dx2 * inv_length;
    const double a0 = d[AXIS * s + e], a1 = d[(AXIS + 1) * s + e], a2 = d[(AXIS + 2) * s + e];
    const double turn = 1.0 / (1.0 + (a0 * n0 + a1 * n1 + a2 * n2));

    // The bond's rotating frame: the shear force and bending moment, normal to a, turn with the
    // bond so that they are normal to n, lengths kept: R v = v - (v.n) (a + n) / (1 + a.n).
    double fs0 = d[FS * s + e], fs1 = d[(FS + 1) * s + e], fs2 = d[(FS + 2) * s + e];
    double mb0 = d[MB * s + e], mb1 = d[(MB + 1) * s + e], mb2 = d[(MB + 2) * s + e];
    const double cf = (fs0 * n0 + fs1 * n1 + fs2 * n2) * turn;
    const double cm = (mb0 * n0 + mb1 * n1 + mb2 * n2) * turn;
    fs0 -= cf * (a0 + n0);
    fs1 -= cf * (a1 + n1);
    fs2 -= cf * (a2 + n2);
    mb0 -= cm * (a0 + n0);
    mb1 -= cm * (a1 + n1);
    mb2 -= cm * (a2 + n2);

    // Velocity of j's surface point at the bond centre relative to i's (rigid-body motion).
    const double arm_i = d[SHARE_I * s + e] * length, arm_j = length - arm_i;
    const double wi0 = w[WI * s + e], wi1 = w[(WI + 1) * s + e], wi2 = w[(WI + 2) * s + e];
    const double wj0 = w[WJ * s + e], wj1 = w[(WJ + 1) * s + e], wj2 = w[(WJ + 2) * s + e];
    const double vr0 = w[DV * s + e] - arm_j * (wj1 * n2 - wj2 * n1) - arm_i * (wi1 * n2 - wi2 * n1);
    const double vr1 = w[(DV + 1) * s + e] - arm_j * (wj2 * n0 - wj0 * n2) - arm_i * (wi2 * n0 - wi0 * n2);
    const double vr2 = w[(DV + 2) * s + e] - arm_j * (wj0 * n1 - wj1 * n0) - arm_i * (wi0 * n1 - wi1 * n0);
    const double vn = vr0 * n0 + vr1 * n1 + vr2 * n2;
    const double vt0 = vr0 - vn * n0, vt1 = vr1 - vn * n1, vt2 = vr2 - vn * n2;
    const double wr0 = wj0 - wi0, wr1 = wj1 - wi1, wr2 = wj2 - wi2;
    const double wr_n = wr0 * n0 + wr1 * n1 + wr2 * n2;

    // Increments on particle i: shear force, P&C 2004 Eq. 12; twisting and bending moments, Eq. 13.
    const double ks_a_dt = d[KS_A * s + e] * dt, kn_i_dt = d[KN_I * s + e] * dt;
    fs0 += ks_a_dt * vt0;
    fs1 += ks_a_dt * vt1;
    fs2 += ks_a_dt * vt2;
    mb0 += kn_i_dt * (wr0 - wr_n * n0);
    mb1 += kn_i_dt * (wr1 - wr_n * n1);
    mb2 += kn_i_dt * (wr2 - wr_n * n2);
    const double mt = d[MT * s + e] + d[KS_J * s + e] * dt * wr_n;
    // the normal force is total, not incremental, so that it cannot drift; a slack bond
    // (a cable) has neither it nor its damping in compression
    const double stretch = length - d[LENGTH0 * s + e];
    const double carried = 1.0 - (stretch < 0.0 ? d[SLACK * s + e] : 0.0);
    const double fn = d[KN_A * s + e] * stretch * carried;

    d[FS * s + e] = fs0;
    d[(FS + 1) * s + e] = fs1;
    d[(FS + 2) * s + e] = fs2;
    d[MB * s + e] = mb0;
    d[(MB + 1) * s + e] = mb1;
    d[(MB + 2) * s + e] = mb2;
    d[MT * s + e] = mt;
    d[AXIS * s + e] = n0;
    d[(AXIS + 1) * s + e] = n1;
    d[(AXIS + 2) * s + e] = n2;
    w[LENGTH * s + e] = length;
    w[FN * s + e] = fn;

    // i is pulled towards j in tension and dragged along with j's relative motion; the shear
    // force acts at the bond centre: arm_i n x F on i, and (-arm_j n) x (-F) on j.
    const double damp_t = d[DAMP_T * s + e], damp_r = d[DAMP_R * s + e];
    const double f0 = fs0 + damp_t * vt0, f1 = fs1 + damp_t * vt1, f2 = fs2 + damp_t * vt2;
    const double axial = fn + carried * d[DAMP_N * s + e] * vn;
    w[FI * s + e] = axial * n0 + f0;
    w[(FI + 1) * s + e] = axial * n1 + f1;
    w[(FI + 2) * s + e] = axial * n2 + f2;
    const double nf0 = n1 * f2 - n2 * f1, nf1 = n2 * f0 - n0 * f2, nf2 = n0 * f1 - n1 * f0;
    const double m0 = mt * n0 + mb0 + damp_r * wr0;
    const double m1 = mt * n1 + mb1 + damp_r * wr1;
    const double m2 = mt * n2 + mb2 + damp_r * wr2;
    w[TI * s + e] = arm_i * nf0 + m0;
    w[(TI + 1) * s + e] = arm_i * nf1 + m1;
    w[(TI + 2) * s + e] = arm_i * nf2 + m2;
    w[TJ * s + e] = arm_j * nf0 - m0;
    w[(TJ + 1) * s + e] = arm_j * nf1 - m1;
    w[(TJ + 2) * s + e] = arm_j * nf2 - m2;
  }
  if (!with_stresses) return;
    // the stresses at the bond's periphery, P&C 2004 Eq. 15, as parallel_bond_stresses
#pragma GCC ivdep
  for (int e = 0; e < n; ++e) {
    const double mb0 = d[MB * s + e], mb1 = d[(MB + 1) * s + e], mb2 = d[(MB + 2) * s + e];
    const double fs0 = d[FS * s + e], fs1 = d[(FS + 1) * s + e], fs2 = d[(FS + 2) * s + e];
    const double radius = d[RADIUS * s + e], area = d[AREA * s + e];
    w[SIGMA * s + e] =
        w[FN * s + e] / area +
        d[BENDING_STRESS * s + e] * (std::sqrt(mb0 * mb0 + mb1 * mb1 + mb2 * mb2) * radius / d[INERTIA * s + e]);
    w[TAU * s + e] =
        std::sqrt(fs0 * fs0 + fs1 * fs1 + fs2 * fs2) / area + std::fabs(d[MT * s + e]) * radius / d[POLAR * s + e];
  }
}

}  // namespace

FLEXNET_VECTOR_VARIANTS
void parallel_bond_batch(int n, int stride, double *bonds, double *work, double dt, bool with_stresses)
{
  if (stride == kBondBlock)
    batch_loop<kBondBlock>(n, stride, bonds, work, dt, with_stresses);
  else
    batch_loop<0>(n, stride, bonds, work, dt, with_stresses);
}

ParallelBondResult parallel_bond_step(const ParallelBondParams &p, ParallelBondState &s, const double dx[3],
                                      const double dv[3], const double wi[3], const double wj[3], double ri, double rj,
                                      double dt, bool with_stresses)
{
  using namespace work_column;
  double bond[bond_column::COUNT] = {0.0}, work[work_column::COUNT] = {0.0};
  bond_batch_set_constants(bond, 1, 0, p, ri, rj);
  bond_batch_set_state(bond, 1, 0, s);
  for (int k = 0; k < 3; ++k) {
    work[DX + k] = dx[k];
    work[DV + k] = dv[k];
    work[WI + k] = wi[k];
    work[WJ + k] = wj[k];
  }
  parallel_bond_batch(1, 1, bond, work, dt, with_stresses);
  bond_batch_get_state(bond, 1, 0, s);
  ParallelBondResult r;
  for (int k = 0; k < 3; ++k) {
    r.fi[k] = work[FI + k];
    r.ti[k] = work[TI + k];
    r.tj[k] = work[TJ + k];
  }
  r.fn = work[FN];
  r.sigma_max = work[SIGMA];
  r.tau_max = work[TAU];
  return r;
}

void parallel_bond_linear_action(const ParallelBondModes &k, const double n[3], double arm_i, double arm_j,
                                 const double in[12], double out[12])
{
  const double *ui = in, *ti = in + 3, *uj = in + 6, *tj = in + 9;
  double turn[3], lever[3], d[3], t[3], f[3], m[3];
  for (int c = 0; c < 3; ++c) turn[c] = arm_i * ti[c] + arm_j * tj[c];
  cross3(n, turn, lever);
  for (int c = 0; c < 3; ++c) {
    d[c] = uj[c] - ui[c] + lever[c];
    t[c] = tj[c] - ti[c];
  }
  const double dn = dot3(d, n), tn = dot3(t, n);
  for (int c = 0; c < 3; ++c) {
    f[c] = k.axial * dn * n[c] + k.shear * (d[c] - dn * n[c]);
    m[c] = k.twisting * tn * n[c] + k.bending * (t[c] - tn * n[c]);
  }
  double nf[3];
  cross3(n, f, nf);
  for (int c = 0; c < 3; ++c) {
    out[c] = -f[c];
    out[3 + c] = -arm_i * nf[c] - m[c];
    out[6 + c] = f[c];
    out[9 + c] = -arm_j * nf[c] + m[c];
  }
}

}  // namespace flexnet
