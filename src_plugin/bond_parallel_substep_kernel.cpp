/* ----------------------------------------------------------------------
   liggghts-flexnet: loops over the net's atoms (see bond_parallel_substep_kernel.h), in a
   variant per instruction set with the same bits (vector_variants.h).
------------------------------------------------------------------------- */

#include "bond_parallel_substep_kernel.h"

#include <cmath>

#include "vector_variants.h"

namespace flexnet {

FLEXNET_VECTOR_VARIANTS
void substep_kick_drift(int n, double h, const double *__restrict__ kick_v, const double *__restrict__ kick_w,
                        const double *__restrict__ held_f, const double *__restrict__ held_t,
                        const double *__restrict__ rate_f, const double *__restrict__ rate_t, int s,
                        const double *__restrict__ bond_f, const double *__restrict__ bond_t, double *__restrict__ x,
                        double *__restrict__ v, double *__restrict__ omega)
{
  const double steps = s;
  for (int j = 0; j < n; ++j) {
    v[j] += kick_v[j] * ((held_f[j] + steps * rate_f[j]) + bond_f[j]);
    omega[j] += kick_w[j] * ((held_t[j] + steps * rate_t[j]) + bond_t[j]);
    x[j] += h * v[j];
  }
}

void make_contact_record(double *record, const double e[3], double delta0, double hertz, double cn, double kt,
                         double ct, const double v_grain[3], const double v_atom[3], const double f0[3])
{
  for (int k = 0; k < 3; ++k) {
    record[k] = e[k];
    record[8 + k] = v_grain[k];
    record[11 + k] = v_atom[k];
    record[14 + k] = f0[k];
  }
  record[3] = delta0;
  record[4] = hertz;
  record[5] = cn;
  record[6] = kt;
  record[7] = ct;
}

void add_contact_change(const double *record, double tau, const double dx[3], const double v[3], double out[3])
{
  const double *e = record, *v_grain = record + 8, *v0 = record + 11, *f0 = record + 14;
  const double delta0 = record[3], hertz = record[4], cn = record[5], kt = record[6], ct = record[7];
  double u[3], dv[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = dx[k] - tau * v_grain[k];
    dv[k] = v[k] - v0[k];
  }
  const double un = e[0] * u[0] + e[1] * u[1] + e[2] * u[2];
  const double delta = delta0 - un;
  if (delta <= 0.0) {
    for (int k = 0; k < 3; ++k) out[k] -= f0[k];
    return;
  }
  const double dvn = e[0] * dv[0] + e[1] * dv[1] + e[2] * dv[2];
  // Hertz: c delta^(3/2), exact in the overlap; the damping's change with the velocity
  const double normal = hertz * (delta * std::sqrt(delta) - delta0 * std::sqrt(delta0)) - cn * dvn;
  for (int k = 0; k < 3; ++k) {
    const double ut = u[k] - un * e[k], vt = dv[k] - dvn * e[k];
    out[k] += normal * e[k] - kt * ut - ct * vt;
  }
}

}  // namespace flexnet
