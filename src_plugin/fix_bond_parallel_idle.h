/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's idle net ('idle V A'): while the
   net is at rest (every sub-stepped particle slower than V and accelerated
   by its total force less than A) and no other particle is within reach
   of it, its sub-steps are skipped, for the net would not move in them;
   they start again at the step where either stops being so. The decision
   depends on the positions, velocities and forces of the step alone, the
   same on every rank and after a restart.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_IDLE_H
#define FLEXNET_FIX_BOND_PARALLEL_IDLE_H

#include "lmptype.h"
#include "pointers.h"

namespace flexnet {

class BondList;

// Whether each of the n atoms moves slower than v_max (m/s) and its force f accelerates it
// less than a_max (m/s^2); v, f in LIGGGHTS's layout (three values per atom).
bool atoms_at_rest(int n, const int *atoms, double *const *v, double *const *f, const double *rmass, double v_max,
                   double a_max);

// Whether any of the n atoms whose mask lacks skip_bit lies inside the box lo..hi (m, three
// values each) widened by margin (m) on every side.
bool any_inside(int n, const int *mask, int skip_bit, double *const *x, const double lo[3], const double hi[3],
                double margin);

class NetIdle : protected LAMMPS_NS::Pointers {
public:
  NetIdle(LAMMPS_NS::LAMMPS *lmp, BondList &list) : Pointers(lmp), list_(list), idle_steps(0), steps(0) {}
  /* Collective: whether the net may skip this step (every rank gets the same answer). Called
     at the step's start, where the forces are the last step's totals. The reach of another
     particle is the box around the net's particles widened by twice the largest diameter of
     any particle and the neighbour skin: no particle travels that far in a step, so the net
     wakes steps before a contact can happen. */
  bool may_skip(int groupbit, double v_max, double a_max);

private:
  BondList &list_;

public:
  LAMMPS_NS::bigint idle_steps, steps;  // of the run so far: skipped, and all
};

}  // namespace flexnet

#endif
