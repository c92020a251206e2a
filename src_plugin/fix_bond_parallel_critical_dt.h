/* ----------------------------------------------------------------------
   liggghts-flexnet: the critical time step of fix bond/parallel's bonds,
   that of the net as a whole. The bonds linearised about the current
   positions (parallel_bond_linear_action) give the net's stiffness K and
   damping C over 6 degrees of freedom per moving atom (the others are held),
   with the masses and moments of inertia in M. Velocity Verlet is stable
   below dt_c = 2 / omega (sqrt(1 + zeta^2) - zeta) for a mode of frequency
   omega and damping ratio zeta; omega_max^2 is the largest eigenvalue of
   M^-1/2 K M^-1/2, and zeta is taken as at most
   lambda_max(M^-1/2 C M^-1/2) / (2 omega_max), both eigenvalues by Lanczos
   iteration over all ranks (lanczos.h). tests/verification/
   test_bond_parallel_critical_dt.py compares the result with the exact
   limit of a test net.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_CRITICAL_DT_H
#define FLEXNET_FIX_BOND_PARALLEL_CRITICAL_DT_H

#include "pointers.h"

namespace flexnet {

class BondList;
class NetGhostComm;

struct CriticalStep {
  double dt;       // s; HUGE_VAL for a net that nothing holds together
  bool converged;  // both Lanczos iterations converged
};

// every rank, with the list built and the ghost communication refreshed for it
CriticalStep bond_parallel_critical_dt(LAMMPS_NS::LAMMPS *lmp, BondList &list, NetGhostComm &comm);

}  // namespace flexnet

#endif
