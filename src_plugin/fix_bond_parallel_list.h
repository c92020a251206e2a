/* ----------------------------------------------------------------------
   liggghts-flexnet: the bonds that fix bond/parallel computes on this rank
   and the net's atoms they act on.

   A bond whose atoms are both local is listed once; one whose partner is a
   ghost is listed here and on the partner's rank, computed on both from
   identical copies of its state in the same order, and each rank applies
   the force to its own atom only, so no reverse communication is needed and
   both ranks reach the same breakage decision. Every bond is computed from
   its lower-ID atom to its higher-ID atom, whichever rank does it.

   The bonds advance as a batch in columns (bond_parallel_kernel.h) in
   blocks of kBondBlock bonds; between two list builds the batch holds their
   current state, which flush_states() copies to the per-atom store
   whenever that is read.

   The sub-steps (fix_bond_parallel_substep.h) work on a copy of the net's
   positions, velocities and spins side by side (the local members first,
   then the group's ghosts), so that they do not visit the atom arrays,
   where the net's atoms lie scattered among the grains.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_LIST_H
#define FLEXNET_FIX_BOND_PARALLEL_LIST_H

#include <string>
#include <vector>
#include "fix_bond_parallel_args.h"
#include "fix_bond_parallel_store.h"
#include "pointers.h"

namespace flexnet {

class BondBreakLog;

// How the fix sees an atom, by its mask.
struct NetMasks {
  int groupbit;       // the fix's group: the atoms bonds may join
  int substep_bit;    // the substep group (0 without sub-stepping)
  int hinge_bit;      // the 'hinges' group: a bond touching one of its atoms is hinged (0: none)
  bool substepping;   // the fix integrates the substep group itself
  std::string group;  // the fix's group's name, for messages
  bool member(int mask) const { return (mask & groupbit) != 0; }
  bool hinged(int mask_i, int mask_j) const { return ((mask_i | mask_j) & hinge_bit) != 0; }
  // moved by the sub-steps: in the fix's group and the substep group
  bool substepped(int mask) const { return (mask & groupbit) && (mask & substep_bit); }
  // moves under the bonds: with sub-steps the atoms they move, else the group's (which some
  // other fix integrates)
  bool integrated(int mask) const { return substepping ? substepped(mask) : member(mask); }
};

struct BondRef {
  int lo, hi;          // local or ghost indices of the lower- and higher-ID atom
  int owner, slot;     // the local atom and slot whose state is stored
  int partner;         // the other atom's index
  int partner_slot;    // its slot for this bond if it is local, else -1
  int lo_net, hi_net;  // lo's and hi's places in the net's copy (net_x, ...)
};

// One evaluation of the bonds.
struct BondPass {
  double dt;      // they advance by this (s); 0 at setup, where no time has passed and nothing breaks
  double time;    // at the end of the step (or sub-step) in progress, for the break records (s)
  bool rows;      // fill the local output's rows
  bool substeps;  // inside the sub-steps: from and to the net's copy, else the atom arrays
};

class BondList : protected LAMMPS_NS::Pointers {
public:
  static const int kLocalColumns = 10;

  BondList(LAMMPS_NS::LAMMPS *lmp, const BondParallelSettings &settings, BondStore &store);
  void set_masks(const NetMasks &masks) { masks_ = masks; }
  const NetMasks &masks() const { return masks_; }

  // Rebuilt whenever the local indices change: at re-neighbouring, after a break, at setup.
  void build();
  void flush_states();
  // bond e of the list: its coefficients (bond_params) and its state as the store holds it
  ParallelBondParams params(int e) const;
  const ParallelBondState &state(int e) const { return store_.state(bonds[e].owner, bonds[e].slot); }
  bool damped() const { return settings_.damped(); }
  double inertia() const { return settings_.inertia; }  // over a solid sphere's (keyword 'inertia')

  /* Advances the bonds (pass), records those that break, and leaves their forces and torques
     on the local members in member_f, member_t; outside the sub-steps it also adds them to the
     atoms' forces and torques (and keeps them in the store's bond forces when the fix
     sub-steps) and updates the members' displacements. */
  void compute(const BondPass &pass, BondBreakLog &breaks);

  // the net's copy: in from the atom arrays, out to them (the local members' values, or with
  // ghosts every place's)
  void copy_net_in();
  void copy_net_out(bool ghosts);

  // the index (local or ghost, the closest image) of atom i's partner in slot, or an error
  int partner_index(int i, int slot) const;
  int rows_filled() const { return rows_filled_; }
  double **rows() { return rows_.rows(); }
  size_t bytes() const;

  std::vector<BondRef> bonds;
  // local atoms of the group, those the sub-steps move first: members[m] for m < nmoving
  std::vector<int> members;
  int nmoving;
  // per bond: lo's and hi's places in members (-1: a ghost), where their values start in the
  // net's copy (3 p) and in the atom arrays (3 i)
  std::vector<int> end_member, end_place, end_atom;
  // the net's copy: net_atom[p] is the atom at place p, net_place[i] atom i's place (-1: not in
  // the group); x, v, omega and each member's bond force and torque, three values each
  std::vector<int> net_atom, net_place;
  std::vector<double> net_x, net_v, net_omega, member_f, member_t;

private:
  // compute()'s parts, block by block
  void gather(int first, int count, const double *xs, const double *vs, const double *ws, bool substeps);
  void record_breaks(int first, int count, const double *xs, const BondPass &pass, BondBreakLog &breaks,
                     std::vector<int> &broken);
  void write_rows(int first, int count, const double *block);
  void sum_ends(int first, int count);
  void apply_to_atoms();
  void remove_broken(const std::vector<int> &broken, bool substeps);

  const BondParallelSettings &settings_;
  BondStore &store_;
  NetMasks masks_;
  std::vector<double> batch_;  // blocks of bond_column::COUNT x kBondBlock values
  std::vector<double> work_;   // one block's inputs and results, reused by every block
  std::vector<char> gone_;     // per bond of the block in hand: broke in this pass
  bool states_stale_;          // the store's copies of the states lag behind the batch
  RowTable<double> rows_;      // the local output of the last pass with rows
  int rows_filled_;
};

}  // namespace flexnet

#endif
