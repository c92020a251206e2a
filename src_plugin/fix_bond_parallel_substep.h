/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's own integration of the net, r-RESPA
   for the bonded forces (Tuckerman, Berne & Martyna 1992): n velocity Verlet
   sub-steps of h = dt / n for the atoms of the substep group, the bonds
   evaluated at every sub-step and every other force (contacts, walls,
   gravity) known only at the step's start (t0) and end (t1): the first half
   kick takes the forces at t0, the last one (at the step's end) those at t1.
   In between, 'coupling held' (the default) keeps the other forces at their
   value at t0, so a contact's force reaches the net half a step late (an
   error of first order in dt); 'coupling linear' extrapolates them in time
   from their values at t0 and at the step before, F(t0 + s) = F0 + s (F0 -
   F(t0 - dt)) / dt, an error of second order for an impact (the rate from
   the last step, as Adams-Bashforth's second-order formula takes it), with
   no impulse on the net, but it amplifies forces that alternate from step
   to step and so drives a net loaded by a standing deposit
   (doc/fix_bond_parallel.md). An atom whose step before was not sub-stepped
   (the first step, or after an idle net's steps) holds its forces for a
   step. 'coupling contact' re-evaluates the grains' contacts at every
   sub-step from their state at t0 (the atom's own motion since t0, the
   grains moving on at their velocities; Hertz's normal force exact in the
   overlap, the damping and tangential spring linear;
   fix_bond_parallel_contacts.h), so the stiff contact of a light net
   particle under a heavy grain is integrated at h, and holds the rest.
   step. With n = 1
   the arithmetic is that of fix nve/sphere, so the run is the unsubstepped
   one bit for bit.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_SUBSTEP_H
#define FLEXNET_FIX_BOND_PARALLEL_SUBSTEP_H

#include <vector>
#include "pointers.h"

namespace flexnet {

class BondBreakLog;
class BondList;
class NetContactRecords;
class BondStore;
class NetGhostComm;

class NetSubsteps : protected LAMMPS_NS::Pointers {
public:
  // contacts: the rows of 'coupling contact', NULL for the other couplings
  NetSubsteps(LAMMPS_NS::LAMMPS *lmp, BondList &list, BondStore &store, NetGhostComm &comm, BondBreakLog &breaks,
              bool linear, const NetContactRecords *contacts)
      : Pointers(lmp), list_(list), store_(store), comm_(comm), breaks_(breaks), linear_(linear), contacts_(contacts)
  {
  }
  /* The step's first half: nsub sub-steps of the step ending at t_end (s), the last one
     filling the local output's rows if rows. */
  void first_half(int nsub, double t_end, bool rows);
  // the closing half kick with this step's total forces
  void second_half(int nsub);

private:
  // the other forces at the start of step (of nsub sub-steps) in held_f_, held_t_, their
  // change per sub-step in rate_f_, rate_t_ (zero where held), and the store's copy of them
  // for the next step
  void hold_forces(long long step, int nsub);
  // 'coupling contact': the moving members with contacts recorded at the last evaluation,
  // with their other forces and positions then
  void gather_contacts(long long step);
  // their other forces at time tau after the step's start, into held_f_
  void contact_forces(double tau);

  BondList &list_;
  BondStore &store_;
  NetGhostComm &comm_;
  BondBreakLog &breaks_;
  bool linear_;  // 'coupling linear'
  const NetContactRecords *contacts_;
  // per moving member, three values each (x, y, z): its other forces and torques at the step's
  // start, their change per sub-step, and its two kick factors (h / m, h / I), for
  // substep_kick_drift
  std::vector<double> held_f_, held_t_, rate_f_, rate_t_, kick_v_, kick_w_;
  // per member with contacts: its place m, its other forces F0 and position x0 at the step's
  // start (3 values each), and where its records' numbers start in contact_r_ (one more entry
  // closes the last member's)
  std::vector<int> contact_m_, contact_first_, contact_r_;
  std::vector<double> contact_f0_, contact_x0_;
};

}  // namespace flexnet

#endif
