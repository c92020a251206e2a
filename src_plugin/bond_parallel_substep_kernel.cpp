/* ----------------------------------------------------------------------
   liggghts-flexnet: loops over the net's atoms (see bond_parallel_substep_kernel.h), in a
   variant per instruction set with the same bits (vector_variants.h).
------------------------------------------------------------------------- */

#include "bond_parallel_substep_kernel.h"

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

}  // namespace flexnet
