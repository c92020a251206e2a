/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's break records (see
   fix_bond_parallel_breaks.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_breaks.h"

#include <algorithm>
#include <utility>
#include "comm.h"
#include "style_io.h"
#include "update.h"

namespace flexnet {

void BondBreakLog::add(int tag_lo, int tag_hi, double time, const double centre[3], double sigma_max, double tau_max)
{
  const double rec[kRecord] = {static_cast<double>(update->ntimestep),
                               time,
                               static_cast<double>(tag_lo),
                               static_cast<double>(tag_hi),
                               centre[0],
                               centre[1],
                               centre[2],
                               sigma_max,
                               tau_max};
  pending_.insert(pending_.end(), rec, rec + kRecord);
}

int BondBreakLog::report()
{
  std::vector<double> records;
  records.swap(pending_);
  int mine = static_cast<int>(records.size()), total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_INT, MPI_SUM, world);
  if (total == 0) return 0;
  total_ += total / kRecord;
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&mine, 1, MPI_INT, &counts[0], 1, MPI_INT, 0, world);
  std::vector<double> all(total);
  if (comm->me == 0)
    for (int p = 1; p < comm->nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  MPI_Gatherv(mine ? &records[0] : NULL, mine, MPI_DOUBLE, &all[0], &counts[0], &offsets[0], MPI_DOUBLE, 0, world);
  if (comm->me == 0) {
    // in time order (sub-steps), then by the bond's atom IDs
    std::vector<std::pair<std::pair<double, std::pair<int, int>>, int>> order;
    for (int r = 0; r < total / kRecord; ++r) {
      const double *rec = &all[r * kRecord];
      order.push_back(std::make_pair(
          std::make_pair(rec[1], std::make_pair(static_cast<int>(rec[2]), static_cast<int>(rec[3]))), r));
    }
    std::sort(order.begin(), order.end());
    for (size_t k = 0; k < order.size(); ++k) {
      const double *rec = &all[order[k].second * kRecord];
      print_line(lmp, format("fix bond/parallel: bond %d-%d broke at step %ld (t = %.9g s) at (%g %g %g) m, "
                             "sigma_max %g Pa, tau_max %g Pa\n",
                             static_cast<int>(rec[2]), static_cast<int>(rec[3]), static_cast<long>(rec[0]), rec[1],
                             rec[4], rec[5], rec[6], rec[7], rec[8]));
    }
  }
  return total / kRecord;
}

}  // namespace flexnet
