/* ----------------------------------------------------------------------
   liggghts-flexnet: registers every style of this package with a LIGGGHTS
   instance. Called by lmp_auto's main() after the LAMMPS object exists and
   before the first input line is read.
------------------------------------------------------------------------- */

#ifndef FLEXNET_STYLES_H
#define FLEXNET_STYLES_H

namespace LAMMPS_NS { class LAMMPS; }

namespace flexnet {
void register_styles(LAMMPS_NS::LAMMPS *lmp);
}

#endif
