/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel, breakable parallel bonds (Potyondy &
   Cundall 2004) between the atoms of a group. Doc: doc/fix_bond_parallel.md

   The style is the LIGGGHTS glue; each job lives in a file named after it:
     fix_bond_parallel_args       its arguments and the bonds' coefficients (pure)
     fix_bond_parallel_store      what each atom carries: bonds, states, x0 (pure)
     fix_bond_parallel_create     the bonds from a fix wirenet or a file of pairs
     fix_bond_parallel_list       the bonds this rank computes, as a batch
     fix_bond_parallel_substep    the net's own r-RESPA integration ('substep')
     fix_bond_parallel_idle       the net that skips its sub-steps while at rest ('idle')
     fix_bond_parallel_contacts   the net's contacts recorded for the sub-steps ('coupling contact')
     fix_bond_parallel_comm       the forward communication of the net's ghosts
     fix_bond_parallel_critical_dt  the bonds' critical time step
     fix_bond_parallel_breaks     the break records and their log
     bond_parallel_kernel         the bond's physics (pure, P&C 2004)
     bond_parallel_substep_kernel the sub-steps' vector loop (pure)
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_H
#define FLEXNET_FIX_BOND_PARALLEL_H

#include "fix.h"
#include "fix_bond_parallel_args.h"
#include "fix_bond_parallel_breaks.h"
#include "fix_bond_parallel_comm.h"
#include "fix_bond_parallel_contacts.h"
#include "fix_bond_parallel_idle.h"
#include "fix_bond_parallel_list.h"
#include "fix_bond_parallel_store.h"
#include "fix_bond_parallel_substep.h"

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

  // where the contact loop records the net's contacts; NULL unless 'coupling contact'
  flexnet::NetContactRecords *contact_records()
  {
    return settings.coupling == flexnet::kCouplingContact ? &contacts : NULL;
  }
  // flexnet::kNetContactsName: contact_records(), for the contact loop (fix_bond_parallel_contacts.h)
  void *extract(const char *name, int &dim);

private:
  flexnet::BondParallelSettings settings;
  flexnet::BondStore store;
  flexnet::BondList list;
  flexnet::NetGhostComm ghosts;
  flexnet::BondBreakLog breaks;
  flexnet::NetContactRecords contacts;
  flexnet::NetSubsteps substeps;
  flexnet::NetIdle idle;
  bool idle_now;       // this step's sub-steps skipped ('idle')
  int nsub;            // sub-steps of this run (1 without sub-stepping)
  double max_length0;  // longest reference length of any bond (m)
  double dt_critical;  // from setup (s)
  bigint stats_step;   // the step stats were computed for (-1: out of date)
  double stats[10];    // intact, broken, max tension, max sigma, max tau, (dt), energy, where the max tension is

  bool substepping() const { return settings.substep_request != 0; }
  void check_integrators();
  void check_contact_coupling(int substep_bit);
  double step_end_time() const;
  void check_time_step();
  void compute_stats();
  void report_breaks();
  void publish_rows();
};

}  // namespace LAMMPS_NS

#endif
