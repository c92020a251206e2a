/* ----------------------------------------------------------------------
   liggghts-flexnet: registers every style of this package with a LIGGGHTS
   instance. Called by lmp_auto's main() after the LAMMPS object exists and
   before the first input line is read.
------------------------------------------------------------------------- */

#ifndef FLEXNET_STYLES_H
#define FLEXNET_STYLES_H

#include <cstdio>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace flexnet {
void register_styles(LAMMPS_NS::LAMMPS *lmp);

// The package's styles as `lmp_auto -h` lists them, after LIGGGHTS's own lists and in their
// manner: a heading per kind, then the names.
void print_styles(FILE *out);
}  // namespace flexnet

#endif
