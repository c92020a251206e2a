/* ----------------------------------------------------------------------
   liggghts-flexnet: the forward communication of the net's ghosts (see
   fix_bond_parallel_comm.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_comm.h"

#include <algorithm>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_bond_parallel_list.h"

namespace flexnet {

NetGhostComm::NetGhostComm(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *fix, BondList &list)
    : Pointers(lmp), fix_(fix), list_(list), vector_(NULL)
{
  calls_[0] = calls_[1] = 0;
}

void NetGhostComm::refresh()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  need_.assign(nlocal + atom->nghost, 0.0);
  for (size_t e = 0; e < list_.bonds.size(); ++e) {
    const BondRef &ref = list_.bonds[e];
    const int ends[2] = {ref.lo, ref.hi};
    for (int k = 0; k < 2; ++k)
      if (ends[k] >= nlocal && list_.masks().integrated(mask[ends[k]])) need_[ends[k]] = 1.0;
  }
  cache_[0].clear();
  cache_[1].clear();
  comm->reverse_comm_variable_fix(fix_);
  // the reverse communication visits the swaps in reverse order
  std::reverse(cache_[0].begin(), cache_[0].end());
  std::reverse(cache_[1].begin(), cache_[1].end());
}

void NetGhostComm::forward(std::vector<double> *vector)
{
  vector_ = vector;
  calls_[0] = calls_[1] = 0;
  comm->forward_comm_variable_fix(fix_);
  vector_ = NULL;
}

int NetGhostComm::pack_forward(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double shift[3] = {0.0, 0.0, 0.0};
  if (pbc_flag) {
    shift[0] = pbc[0] * domain->xprd;
    shift[1] = pbc[1] * domain->yprd;
    shift[2] = pbc[2] * domain->zprd;
    if (domain->triclinic) {
      shift[0] += pbc[5] * domain->xy + pbc[4] * domain->xz;
      shift[1] += pbc[3] * domain->yz;
    }
  }
  const std::vector<int> &picked = picks(0, list, n);
  const std::vector<int> &place = list_.net_place;
  int m = 0;
  if (vector_) {
    for (size_t a = 0; a < picked.size(); ++a)
      for (int k = 0; k < kVectorSize; ++k) buf[m++] = (*vector_)[kVectorSize * place[picked[a]] + k];
    return m;
  }
  for (size_t a = 0; a < picked.size(); ++a) {
    const int p = 3 * place[picked[a]];
    for (int k = 0; k < 3; ++k) buf[m++] = list_.net_x[p + k] + shift[k];
    for (int k = 0; k < 3; ++k) buf[m++] = list_.net_v[p + k];
    for (int k = 0; k < 3; ++k) buf[m++] = list_.net_omega[p + k];
  }
  return m;
}

void NetGhostComm::unpack_forward(int n, int first, double *buf)
{
  const std::vector<int> &picked = picks(1, NULL, n, first);
  const std::vector<int> &place = list_.net_place;
  int m = 0;
  if (vector_) {
    for (size_t a = 0; a < picked.size(); ++a)
      for (int k = 0; k < kVectorSize; ++k) (*vector_)[kVectorSize * place[picked[a]] + k] = buf[m++];
    return;
  }
  for (size_t a = 0; a < picked.size(); ++a) {
    const int p = 3 * place[picked[a]];
    for (int k = 0; k < 3; ++k) list_.net_x[p + k] = buf[m++];
    for (int k = 0; k < 3; ++k) list_.net_v[p + k] = buf[m++];
    for (int k = 0; k < 3; ++k) list_.net_omega[p + k] = buf[m++];
  }
}

// refresh: the receiving side's flags of one swap's ghosts, sent to their owners
int NetGhostComm::pack_reverse(int n, int first, double *buf)
{
  Pick pick;
  pick.list = NULL;
  pick.first = first;
  pick.n = n;
  for (int e = 0; e < n; ++e) {
    buf[e] = need_[first + e];
    if (buf[e] != 0.0) pick.atoms.push_back(first + e);
  }
  cache_[1].push_back(pick);
  return n;
}

// refresh: the sending side flags the atoms of its send list that are needed
void NetGhostComm::unpack_reverse(int n, int *list, double *buf)
{
  Pick pick;
  pick.list = list;
  pick.first = 0;
  pick.n = n;
  for (int e = 0; e < n; ++e)
    if (buf[e] != 0.0) {
      need_[list[e]] = 1.0;
      pick.atoms.push_back(list[e]);
    }
  cache_[0].push_back(pick);
}

/* The atoms of the swap in progress on one side (0: send, 1: receive); the swaps come in the
   order refresh recorded them, with the same arguments. */
const std::vector<int> &NetGhostComm::picks(int side, const int *list, int n, int first)
{
  const size_t k = calls_[side]++;
  const std::vector<Pick> &cached = cache_[side];
  if (k >= cached.size() || cached[k].list != list || cached[k].first != first || cached[k].n != n)
    error->one(FLERR, "fix bond/parallel: the communication's swaps changed since the ghosts were last set up");
  return cached[k].atoms;
}

}  // namespace flexnet
