/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's own integration of the net, r-RESPA
   for the bonded forces (Tuckerman, Berne & Martyna 1992): n velocity Verlet
   sub-steps of h = dt / n for the atoms of the substep group, the bonds
   evaluated at every sub-step and every other force (contacts, walls,
   gravity) held at its value of the step before; the last half kick (at the
   step's end) takes this step's forces. With n = 1 the arithmetic is that of
   fix nve/sphere, so the run is the unsubstepped one bit for bit.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_SUBSTEP_H
#define FLEXNET_FIX_BOND_PARALLEL_SUBSTEP_H

#include <vector>
#include "pointers.h"

namespace flexnet {

class BondBreakLog;
class BondList;
class NetGhostComm;

class NetSubsteps : protected LAMMPS_NS::Pointers {
public:
  NetSubsteps(LAMMPS_NS::LAMMPS *lmp, BondList &list, NetGhostComm &comm, BondBreakLog &breaks)
      : Pointers(lmp), list_(list), comm_(comm), breaks_(breaks)
  {
  }
  /* The step's first half: nsub sub-steps of the step ending at t_end (s), the last one
     filling the local output's rows if rows. */
  void first_half(int nsub, double t_end, bool rows);
  // the closing half kick with this step's total forces
  void second_half(int nsub);

private:
  BondList &list_;
  NetGhostComm &comm_;
  BondBreakLog &breaks_;
  // per moving member, three values each (x, y, z): its other forces and torques, held over
  // the sub-steps, and its two kick factors (h / m, h / I), for substep_kick_drift
  std::vector<double> held_f_, held_t_, kick_v_, kick_w_;
};

}  // namespace flexnet

#endif
