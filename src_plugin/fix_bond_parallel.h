/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel, breakable parallel bonds (Potyondy &
   Cundall 2004, kernel in parallel_bond.h) between the atoms of a group.
   Doc: doc/fix_bond_parallel.md

   Every bonded atom carries the list of its partners (atom IDs) and, for
   each, a copy of the bond's state. A bond whose atoms are on one rank is
   computed once, in the lower-ID atom's copy, and the other copy is synced
   before atoms migrate (restart files take the lower-ID atom's copy). A bond that spans two ranks
   is computed on both (the partner is a ghost) from identical copies in the
   same order, and each rank applies the force to its own atom only, so no
   reverse communication is needed and both ranks reach the same breakage
   decision.

   With 'substep' the fix also integrates the net's free atoms, in n velocity
   Verlet sub-steps per time step (r-RESPA for the bonded forces): the other
   forces on them (contacts, gravity) are held from the step before, the bonds
   are evaluated at every sub-step, and the net's ghosts are refreshed by a
   forward communication of the group's atoms only.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_H
#define FLEXNET_FIX_BOND_PARALLEL_H

#include <string>
#include <vector>
#include "fix.h"
#include "parallel_bond.h"

namespace LAMMPS_NS {

class FixBondParallel : public Fix {
public:
  FixBondParallel(class LAMMPS *, int, char **);
  ~FixBondParallel();
  int setmask();
  void post_create();
  void init();
  void setup(int);
  void initial_integrate(int);
  void final_integrate();
  void pre_exchange();
  void pre_neighbor();
  void post_force(int);
  void post_run();
  double extend_cut_ghost();
  double compute_vector(int);
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  int pack_reverse_comm(int, int, double *);
  void unpack_reverse_comm(int, int *, double *);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  void write_restart(FILE *);
  void restart(char *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  double memory_usage();

  // Creates bonds between the atom pairs (tag_a, tag_b) of a list that every rank holds whole.
  void create_bonds(const std::vector<int> &pairs);

private:
  // coefficients as given
  bool modulus_mode;          // stiffness from Young's and shear moduli (kn = E/L0, ks = G/L0)
  double kn_or_e, ks_or_g;    // Pa/m, or Pa in modulus mode
  double lambda;              // bond radius multiplier (-)
  double zeta_n, zeta_t, zeta_r;  // damping ratios (-)
  bool damped, periodic;      // from init(): any damping, any periodic dimension
  double sigma_c, tau_c;      // strengths (Pa), 0 = unbreakable
  int maxbond;                // bonds per atom that the arrays hold
  bool dt_error;              // dt above the critical step: error (true) or warning
  std::string source_fix, source_file;
  int substep_request;        // 0: no sub-stepping, -1: auto, n > 0: n sub-steps
  std::string substep_group;  // the atoms this fix integrates with sub-stepping
  int substep_bit;            // its group bit
  int nsub;                   // sub-steps of this run (1 without sub-stepping)

  // per-atom data (owned atoms)
  int *nbond;                 // number of intact bonds
  int **partner;              // partner atom IDs
  flexnet::ParallelBondState **state;  // one state per bond, identical on both atoms
  double **x0;                // position at bonding (m)
  // the per-atom output (m): displacement from x0 (x, y, z, length), then the largest |x|,
  // |y|, |z| and length it has reached, updated every step
  static const int kDispColumns = 8;
  static const int kPeakValues = 4;   // columns 4-7, carried by exchange and restart
  double **disp;
  double **bond_ft;           // force and torque of the bonds at the last evaluation (N, N m)

  // the bonds this rank computes (see build_bond_list)
  struct BondRef {
    int lo, hi;                // local or ghost indices of the lower- and higher-ID atom
    int owner, slot;           // the local atom and slot whose state is stored
    int partner;               // the other atom's index
    int partner_slot;          // its slot for this bond if it is local, else -1
    int lo_net, hi_net;        // lo's and hi's places in the sub-steps' copy (net_x, ...)
  };
  std::vector<BondRef> bonds_here;
  // the same bonds as batches in columns (parallel_bond.h), in blocks of a few dozen bonds:
  // their constants and state; between two list builds it holds the bonds' current state,
  // which flush_states() copies to the per-atom arrays when they are read
  std::vector<double> batch;
  std::vector<double> work;   // one block's inputs and results, reused by every block
  bool states_stale;          // the per-atom copies of the states lag behind the batch
  // local atoms of the group, those this fix integrates (substep) first: members_here[m] for
  // m < nmoving, so that the sub-steps' loops run over consecutive places
  std::vector<int> members_here;
  int nmoving;
  std::vector<int> end_member;     // per bond here: lo's and hi's places in members_here (-1: a ghost)
  std::vector<int> end_place, end_atom;  // per bond here: where lo's and hi's values start in the
                                         // sub-steps' copy (3 p) and in the atom arrays (3 i)
  // per moving member, three values each (x, y, z): its other forces and torques, held over
  // the sub-steps, and its two kick factors (h / m, h / I), for flexnet::substep_kick_drift
  std::vector<double> held_f, held_t, kick_v, kick_w;
  // The sub-steps work on a copy of the group's positions, velocities and spins, side by side
  // (the local members first, in members_here's order, then the group's ghosts), and of the
  // members' bond forces, so that they do not visit the atom arrays, where the net's atoms lie
  // scattered among the grains: net_atom[p] is the atom at place p, net_place[i] atom i's place
  // (-1: not in the group); member_f and member_t also collect each member's bond forces and
  // torques (three values each) as compute_bonds sums them, with or without sub-steps.
  std::vector<int> net_atom, net_place;
  std::vector<double> net_x, net_v, net_omega, member_f, member_t;
  std::vector<double> pending_breaks;  // break records of this step, logged at its end
  // The atoms each swap of the sub-steps' forward communication carries, found once per new
  // set of ghosts (refresh_comm_picks): the send list's entries (side 0) or the ghost range's
  // (side 1), in their order, with the swap's arguments they were found for.
  struct CommPick {
    const int *list;
    int first, n;
    std::vector<int> atoms;
  };
  std::vector<CommPick> comm_cache[2];  // per swap: send side (0), receive side (1)
  std::vector<double> comm_need;        // per atom while the picks are found: 1 if sent
  std::vector<double> *comm_vector;     // non-NULL: the swaps carry this vector's 6 values per place
  size_t comm_calls[2];                 // swaps packed / unpacked in this communication

  // per-bond output of the last dumped step (local array)
  int maxlocal_rows;          // rows local_rows can hold (size_local_rows: rows filled)
  double **local_rows;

  // global bookkeeping
  double max_length0;         // longest reference length of any bond (m)
  double broken_total;        // bonds broken so far in all runs
  double dt_critical;         // from setup (s)
  bigint stats_step;
  double stats[5];            // intact, broken, max tension, max sigma, max tau

  flexnet::ParallelBondParams params_for(const flexnet::ParallelBondState &s, int i, int j) const;
  void build_bond_list();
  void flush_states();
  void compute_bonds(double dt, bool want_rows, double time, bool substeps);
  void copy_net_in();
  void copy_net_out(bool ghosts);
  bool breakable() const { return sigma_c > 0.0 || tau_c > 0.0; }  // a strength is given
  // an atom (by its mask) that the sub-steps move: in the fix's group and the substep group
  bool substepped(int atom_mask) const { return (atom_mask & groupbit) && (atom_mask & substep_bit); }
  // an atom (by its mask) that moves under the bonds: with sub-steps the atoms they move, else
  // the group's (which some other fix integrates)
  bool integrated(int atom_mask) const
  {
    return substep_request != 0 ? substepped(atom_mask) : (atom_mask & groupbit) != 0;
  }
  void add_bond_forces();
  void refresh_comm_picks();
  void forward_comm_net(std::vector<double> *vector);
  const std::vector<int> &comm_picks(int side, const int *list, int n, int first = 0);
  void check_integrators();
  double step_end_time() const;
  void compute_critical_dt();
  void compute_stats();
  void log_breaks();
  int find_slot(int i, int partner_tag) const;
  static int restart_record_length(int bonds);
  int pack_bonds(int i, double *buf) const;
  int unpack_bonds(int i, const double *buf, bool with_peaks = true);
  void remove_slot(int i, int slot);
  int partner_index(int i, int slot) const;
  void count_bonds(bigint &bonds, double &longest);
};

}  // namespace LAMMPS_NS

#endif
