/* ----------------------------------------------------------------------
   liggghts-flexnet: style registration for lmp_auto.
------------------------------------------------------------------------- */

#include "flexnet_styles.h"
#include "lammps.h"
#include "fix_bond_parallel.h"
#include "fix_wirenet.h"
#include "private_access.h"
#include "rolling_model_cdt_own.h"

namespace {
template<typename T>
LAMMPS_NS::Fix *create_fix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
}  // namespace

void flexnet::register_styles(LAMMPS_NS::LAMMPS *lmp)
{
  // Contact sub-models live in process-wide factories, so they survive LIGGGHTS's `clear`.
  register_rolling_model_cdt_own();
  // Fix styles live in the Modify instance, which `clear` recreates: see README (restrictions).
  fix_map(lmp->modify)["wirenet"] = &create_fix<LAMMPS_NS::FixWirenet>;
  fix_map(lmp->modify)["bond/parallel"] = &create_fix<LAMMPS_NS::FixBondParallel>;
}
