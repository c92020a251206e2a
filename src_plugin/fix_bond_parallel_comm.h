/* ----------------------------------------------------------------------
   liggghts-flexnet: the forward communication of the net's ghosts for fix
   bond/parallel's sub-steps and its critical time step.

   The sub-steps need the current position, velocity and spin of the ghosts
   their bonds use; each swap of LIGGGHTS's forward communication carries only
   those, not the ghost layer's whole net. Which atoms a swap carries is found
   once per new set of ghosts (refresh): a ghost that a bond here uses and
   that moves, and any atom a later swap passes on to a rank that needs it.
   Each rank flags the ghosts it needs and a reverse communication (last swap
   first) takes the flags back along the swaps to the atoms' owners, so that
   both sides of a swap list the same atoms in the same order. A bond that
   breaks in between leaves the picks a superset of what is needed, which is
   harmless; finding them anew there would be a collective call on one rank.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_COMM_H
#define FLEXNET_FIX_BOND_PARALLEL_COMM_H

#include <vector>
#include "pointers.h"

namespace LAMMPS_NS {
class Fix;
}

namespace flexnet {

class BondList;

class NetGhostComm : protected LAMMPS_NS::Pointers {
public:
  static const int kForwardSize = 9;  // x, v, omega of a ghost atom of the group
  static const int kVectorSize = 6;   // values per place of a vector (critical_dt's u, theta)

  NetGhostComm(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *fix, BondList &list);
  // which atoms each swap carries, for the list's bonds as they are now (every rank)
  void refresh();
  // the net's copy of the ghosts (net_x, net_v, net_omega) from their owners, or, given a
  // vector, its kVectorSize values per place (every rank)
  void forward(std::vector<double> *vector = NULL);

  // the fix's communication hooks
  int pack_forward(int n, int *list, double *buf, int pbc_flag, int *pbc);
  void unpack_forward(int n, int first, double *buf);
  int pack_reverse(int n, int first, double *buf);
  void unpack_reverse(int n, int *list, double *buf);

private:
  struct Pick {  // the atoms one swap carries, with the swap's arguments they were found for
    const int *list;
    int first, n;
    std::vector<int> atoms;
  };
  const std::vector<int> &picks(int side, const int *list, int n, int first = 0);

  LAMMPS_NS::Fix *fix_;
  BondList &list_;
  std::vector<Pick> cache_[2];   // per swap: send side (0), receive side (1)
  std::vector<double> need_;     // per atom while the picks are found: 1 if sent
  std::vector<double> *vector_;  // non-NULL: the swaps carry this vector
  size_t calls_[2];              // swaps packed / unpacked in this communication
};

}  // namespace flexnet

#endif
