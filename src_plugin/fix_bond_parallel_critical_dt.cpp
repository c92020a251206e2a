/* ----------------------------------------------------------------------
   liggghts-flexnet: the bonds' critical time step (see
   fix_bond_parallel_critical_dt.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_critical_dt.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>
#include "atom.h"
#include "fix_bond_parallel_comm.h"
#include "fix_bond_parallel_list.h"
#include "lammps.h"
#include "mpi.h"
#include "lanczos.h"
#include "sphere.h"

namespace flexnet {

namespace {

const int kDof = NetGhostComm::kVectorSize;  // per particle: u, theta
// Converged when the largest Ritz value changes by at most this over 10 iterations (the
// 151-particle test net takes 70-80 iterations, the full-scale net 310-320).
const int kLanczosMaxIterations = 1000;
const double kLanczosTolerance = 1e-10;

struct LinearBond {
  ParallelBondModes k, c;
  double n[3], arm_lo, arm_hi;
};

}  // namespace

CriticalStep bond_parallel_critical_dt(LAMMPS_NS::LAMMPS *lmp, BondList &list, NetGhostComm &comm)
{
  LAMMPS_NS::Atom *atom = lmp->atom;
  const int *mask = atom->mask, *tag = atom->tag;
  const double *rmass = atom->rmass, *radius = atom->radius;
  double **x = atom->x;
  const std::vector<BondRef> &bonds = list.bonds;
  const size_t places = list.net_atom.size(), members = list.members.size();
  // per place: 1 / sqrt(m) and 1 / sqrt(I) (0 for an atom held still)
  std::vector<double> scale(2 * places, 0.0);
  for (size_t p = 0; p < places; ++p) {
    const int i = list.net_atom[p];
    if (!list.masks().integrated(mask[i])) continue;
    scale[2 * p] = 1.0 / std::sqrt(rmass[i]);
    scale[2 * p + 1] = 1.0 / std::sqrt(list.inertia() * sphere_inertia(rmass[i], radius[i]));
  }
  std::vector<LinearBond> linear(bonds.size());
  for (size_t e = 0; e < bonds.size(); ++e) {
    const BondRef &ref = bonds[e];
    const double length0 = list.state(static_cast<int>(e)).length0;
    const ParallelBondParams p = list.params(static_cast<int>(e));
    const double rl = radius[ref.lo], rh = radius[ref.hi];
    LinearBond &b = linear[e];
    b.k = parallel_bond_stiffness(p, rl, rh);
    b.c = parallel_bond_damping(p);
    for (int k = 0; k < 3; ++k) b.n[k] = x[ref.hi][k] - x[ref.lo][k];
    normalise3(b.n);
    b.arm_lo = bond_arm_i(length0, rl, rh);
    b.arm_hi = length0 - b.arm_lo;
  }

  // y = M^-1/2 A M^-1/2 q over the local members' entries, A = K or C: the ghosts' entries
  // of q come from their owners, each bond adds its action on its local ends
  std::vector<double> full(kDof * places, 0.0);
  bool damping_matrix = false;
  const std::function<void(const double *, double *)> apply = [&](const double *q, double *y) {
    std::copy(q, q + kDof * members, full.begin());
    comm.forward(&full);
    std::fill(y, y + kDof * members, 0.0);
    for (size_t e = 0; e < bonds.size(); ++e) {
      const LinearBond &b = linear[e];
      const int p[2] = {bonds[e].lo_net, bonds[e].hi_net};
      const int m[2] = {list.end_member[2 * e], list.end_member[2 * e + 1]};
      double in[2 * kDof], out[2 * kDof];
      for (int side = 0; side < 2; ++side)
        for (int k = 0; k < kDof; ++k) in[kDof * side + k] = scale[2 * p[side] + k / 3] * full[kDof * p[side] + k];
      parallel_bond_linear_action(damping_matrix ? b.c : b.k, b.n, b.arm_lo, b.arm_hi, in, out);
      for (int side = 0; side < 2; ++side)
        if (m[side] >= 0)
          for (int k = 0; k < kDof; ++k) y[kDof * m[side] + k] += scale[2 * p[side] + k / 3] * out[kDof * side + k];
    }
  };
  const std::function<double(double)> sum = [&](double mine) {
    double all = 0.0;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
    return all;
  };
  std::vector<double> start(kDof * members, 0.0);
  for (size_t m = 0; m < members; ++m)
    if (scale[2 * m] > 0.0)
      for (int k = 0; k < kDof; ++k)
        start[kDof * m + k] = lanczos_start_entry(static_cast<long long>(tag[list.members[m]]) * kDof + k);
  const int n = static_cast<int>(start.size());
  const double *q0 = start.empty() ? NULL : &start[0];
  const LanczosResult stiff = lanczos_largest(n, q0, apply, sum, kLanczosMaxIterations, kLanczosTolerance);
  damping_matrix = true;
  const bool damped = list.damped();
  const LanczosResult damp =
      damped ? lanczos_largest(n, q0, apply, sum, kLanczosMaxIterations, kLanczosTolerance) : LanczosResult();
  CriticalStep result;
  result.converged = stiff.converged && (!damped || damp.converged);
  result.dt = stiff.value > 0.0 ? damped_critical_dt(1.0, stiff.value, damped ? damp.value : 0.0) : HUGE_VAL;
  return result;
}

}  // namespace flexnet
