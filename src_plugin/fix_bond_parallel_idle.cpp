/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's idle net (see
   fix_bond_parallel_idle.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_idle.h"

#include <mpi.h>
#include <algorithm>
#include <cmath>
#include "atom.h"
#include "fix_bond_parallel_list.h"
#include "neighbor.h"

namespace flexnet {

bool atoms_at_rest(int n, const int *atoms, double *const *v, double *const *f, const double *rmass, double v_max,
                   double a_max)
{
  const double v2 = v_max * v_max, a2 = a_max * a_max;
  for (int m = 0; m < n; ++m) {
    const int i = atoms[m];
    const double *vi = v[i], *fi = f[i];
    const double speed2 = vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2];
    const double force2 = fi[0] * fi[0] + fi[1] * fi[1] + fi[2] * fi[2];
    if (!(speed2 < v2) || !(force2 < a2 * rmass[i] * rmass[i])) return false;
  }
  return true;
}

bool any_inside(int n, const int *mask, int skip_bit, double *const *x, const double lo[3], const double hi[3],
                double margin)
{
  for (int i = 0; i < n; ++i) {
    if (mask[i] & skip_bit) continue;
    const double *xi = x[i];
    if (xi[0] > lo[0] - margin && xi[0] < hi[0] + margin && xi[1] > lo[1] - margin && xi[1] < hi[1] + margin &&
        xi[2] > lo[2] - margin && xi[2] < hi[2] + margin)
      return true;
  }
  return false;
}

bool NetIdle::may_skip(int groupbit, double v_max, double a_max)
{
  ++steps;
  // the net at rest: its sub-stepped particles
  const int moving = !atoms_at_rest(list_.nmoving, list_.members.empty() ? NULL : &list_.members[0], atom->v, atom->f,
                                    atom->rmass, v_max, a_max);
  int any_moving = 0;
  MPI_Allreduce(&moving, &any_moving, 1, MPI_INT, MPI_MAX, world);
  if (any_moving) return false;
  // nothing else within reach: the net's box (its local atoms) and the largest radius
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;
  // lo, -hi and -(largest radius), all reduced by one minimum
  double box[7] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, 0.0};
  for (int i = 0; i < nlocal; ++i) {
    box[6] = std::min(box[6], -atom->radius[i]);
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], x[i][k]);
      box[3 + k] = std::min(box[3 + k], -x[i][k]);
    }
  }
  double global[7];
  MPI_Allreduce(box, global, 7, MPI_DOUBLE, MPI_MIN, world);
  const double lo[3] = {global[0], global[1], global[2]}, hi[3] = {-global[3], -global[4], -global[5]};
  const double global_rmax = -global[6];
  const int near = any_inside(nlocal, mask, groupbit, x, lo, hi, 4.0 * global_rmax + neighbor->skin);
  int any_near = 0;
  MPI_Allreduce(&near, &any_near, 1, MPI_INT, MPI_MAX, world);
  if (!any_near) ++idle_steps;
  return !any_near;
}

}  // namespace flexnet
