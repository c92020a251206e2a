/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's 'coupling contact', the grains'
   contacts with the net recorded for the net's sub-steps. The package's
   contact loop (pair_gran_contact_loop.cpp, contact_loop flexnet) records every
   contact of an atom of the substep group with an atom the sub-steps do not
   move when it evaluates the contacts (bond_parallel_substep_kernel.h); the
   next step's sub-steps re-evaluate them. Records name the atom by its
   local index, valid from the force evaluation to the next step's start,
   when no atom has moved between ranks or been sorted; a step whose
   contacts the stock loop evaluated (an energy tally, say) has no records
   and the sub-steps hold its forces. Pure: no LIGGGHTS dependency.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_CONTACTS_H
#define FLEXNET_FIX_BOND_PARALLEL_CONTACTS_H

#include <vector>

namespace flexnet {

// The one tie between the contact loop and the net: a fix that wants its atoms' contacts
// recorded answers Fix::extract(kNetContactsName, dim) with its NetContactRecords (NULL when it
// does not), so the loop needs this header only, not the fix's.
const char *const kNetContactsName = "flexnet/net_contacts";

class NetContactRecords {
public:
  NetContactRecords() : connected(false), groupbit(0), step_(-1) {}

  // a new evaluation of the contacts at step: no records
  void begin(long long step);
  // a new record for local atom i (kContactValues values, to be filled; valid until the next add)
  double *add(int i);
  // the records of the evaluation at step (none if the last evaluation was at another step)
  int count(long long step) const { return step == step_ ? static_cast<int>(atoms_.size()) : 0; }
  int atom(int r) const { return atoms_[r]; }
  const double *record(int r) const;

  bool connected;  // a contact loop that records the contacts is set up (pair_style gran, the package's loop)
  int groupbit;    // the atoms whose contacts are recorded (the substep group's bit)

private:
  long long step_;               // the evaluation's step (-1: none)
  std::vector<int> atoms_;       // per record: the local atom
  std::vector<double> records_;  // kContactValues values per record
};

}  // namespace flexnet

#endif
