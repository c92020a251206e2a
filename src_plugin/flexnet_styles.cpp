/* ----------------------------------------------------------------------
   liggghts-flexnet: style registration for lmp_auto.
------------------------------------------------------------------------- */

#include "flexnet_styles.h"
#include "rolling_model_cdt_own.h"

void flexnet::register_styles(LAMMPS_NS::LAMMPS *)
{
  // Contact sub-models live in process-wide factories, so they survive LIGGGHTS's `clear`.
  register_rolling_model_cdt_own();
}
