/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's break records. A bond that breaks is
   recorded by the rank that owns its lower-ID atom; at the end of the step
   the records are gathered on rank 0 and printed in time and ID order, so
   the log is the same on any number of ranks.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_BREAKS_H
#define FLEXNET_FIX_BOND_PARALLEL_BREAKS_H

#include <vector>
#include "pointers.h"

namespace flexnet {

class BondBreakLog : protected LAMMPS_NS::Pointers {
public:
  explicit BondBreakLog(LAMMPS_NS::LAMMPS *lmp) : Pointers(lmp), total_(0.0) {}
  // a bond lo-hi (atom IDs) broke at the time (s) of the step in progress, at its centre
  // (m), with these peak stresses (Pa)
  void add(int tag_lo, int tag_hi, double time, const double centre[3], double sigma_max, double tau_max);
  // every rank: prints this step's breaks; returns how many there were (all ranks)
  int report();
  double total() const { return total_; }  // broken so far in all runs (restart files keep it)
  void set_total(double total) { total_ = total; }

private:
  // step, time, tag lo, tag hi, x, y, z, sigma_max, tau_max
  static const int kRecord = 9;
  std::vector<double> pending_;
  double total_;
};

}  // namespace flexnet

#endif
