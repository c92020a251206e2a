/* ----------------------------------------------------------------------
   liggghts-flexnet: making fix bond/parallel's bonds: the atom ID pairs
   from a fix wirenet or from a file (read on rank 0 and broadcast), and the
   bonds between them, each with the current distance of its atoms as its
   reference length.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_CREATE_H
#define FLEXNET_FIX_BOND_PARALLEL_CREATE_H

#include <string>
#include <vector>
#include "pointers.h"

namespace flexnet {

class BondStore;
struct BondParallelSettings;

// The pairs (tag_a, tag_b, ...) that settings name ('from' or 'file'), whole on every rank.
std::vector<int> bond_pairs(LAMMPS_NS::LAMMPS *lmp, const BondParallelSettings &settings);

/* Bonds between the pairs, whose atoms must be in the group (groupbit, named group); every
   rank gives its own atoms their bonds, and the group's atoms their reference positions x0. */
void create_bonds(LAMMPS_NS::LAMMPS *lmp, BondStore &store, int groupbit, const std::string &group,
                  const std::vector<int> &pairs);

// The bonds (each once) and the longest reference length (m), over all ranks.
void count_bonds(LAMMPS_NS::LAMMPS *lmp, const BondStore &store, LAMMPS_NS::bigint &bonds, double &longest);

}  // namespace flexnet

#endif
