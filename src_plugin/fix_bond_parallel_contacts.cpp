/* ----------------------------------------------------------------------
   liggghts-flexnet: the net's recorded contacts (see
   fix_bond_parallel_contacts.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_contacts.h"

#include <cstddef>
#include "bond_parallel_substep_kernel.h"

namespace flexnet {

void NetContactRecords::begin(long long step)
{
  atoms_.clear();
  records_.clear();
  step_ = step;
}

double *NetContactRecords::add(int i)
{
  atoms_.push_back(i);
  records_.resize(records_.size() + kContactValues, 0.0);
  return &records_[records_.size() - kContactValues];
}

const double *NetContactRecords::record(int r) const
{
  return &records_[static_cast<size_t>(r) * kContactValues];
}

}  // namespace flexnet
