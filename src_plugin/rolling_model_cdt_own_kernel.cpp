/* ----------------------------------------------------------------------
   liggghts-flexnet: the rolling torque's per-particle part over many
   particles (see rolling_model_cdt_own_kernel.h), in a variant per instruction set with
   the same bits (vector_variants.h).
------------------------------------------------------------------------- */

#include "rolling_model_cdt_own_kernel.h"

#include "vector_variants.h"

namespace flexnet {

FLEXNET_VECTOR_VARIANTS
void spin_states(int n, const double *__restrict__ omega, const double *__restrict__ mass,
                 const double *__restrict__ radius, double dt, bool stop_limit, SpinState *__restrict__ states)
{
  for (int i = 0; i < n; ++i) states[i] = spin_state(omega + 3 * i, sphere_inertia(mass[i], radius[i]), dt, stop_limit);
}

}  // namespace flexnet
