/* ----------------------------------------------------------------------
   liggghts-flexnet: fix wirenet, creates the particles of a rhombic wire
   mesh (fix_wirenet_kernel.h) in a plane of the box. Doc: doc/fix_wirenet.md
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_WIRENET_H
#define FLEXNET_FIX_WIRENET_H

#include <vector>
#include "fix.h"

namespace LAMMPS_NS {

class FixWirenet : public Fix {
public:
  FixWirenet(class LAMMPS *, int, char **);
  int setmask() { return 0; }
  // The wire segments between neighbours as atom-ID pairs (a1 b1 a2 b2 ...), for fix bond/parallel.
  const std::vector<int> &bond_tags() const { return bonds; }

private:
  std::vector<int> bonds;
};

}  // namespace LAMMPS_NS

#endif
