/* ----------------------------------------------------------------------
   liggghts-flexnet: style registration for lmp_auto.
------------------------------------------------------------------------- */

#include "flexnet_styles.h"
#include "check_vars.h"
#include "input.h"
#include "lammps.h"
#include "fix_bond_parallel.h"
#include "fix_wirenet.h"
#include "pair_gran_contact_loop.h"
#include "private_access.h"
#include "rolling_model_cdt_own.h"

namespace {
template <typename T>
LAMMPS_NS::Fix *create_fix(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

struct FixStyle {
  const char *name;
  flexnet::FixCreator create;  // the type of Modify's style table (private_access.h)
};
// The package's fix styles, registered and listed from this one table.
const FixStyle kFixStyles[] = {
    {"bond/parallel", &create_fix<LAMMPS_NS::FixBondParallel>},
    {"wirenet", &create_fix<LAMMPS_NS::FixWirenet>},
};
}  // namespace

void flexnet::register_styles(LAMMPS_NS::LAMMPS *lmp)
{
  // Contact sub-models and pair styles live in process-wide factories, so they survive
  // LIGGGHTS's `clear`: the rolling model with its combinations, the package's contact loop as
  // the pair style of hertz tangential history cdt/own.
  register_rolling_model_cdt_own(&create_pair_gran_contact_loop);
  // Fix styles live in the Modify instance, which `clear` recreates: see README (restrictions).
  for (const FixStyle &style : kFixStyles) fix_map(lmp->modify)[style.name] = style.create;
  // Commands live in the Input instance, which `clear` keeps.
  command_map(lmp->input)["check_vars"] = &check_vars_command;
}

void flexnet::print_styles(FILE *out)
{
  fprintf(out, "\n* Rolling models for pair gran and fix wall/gran (liggghts-flexnet):\n\n");
  fprintf(out, "%-32s", kCdtOwnName);
  fprintf(out, "\n\n* Fix styles (liggghts-flexnet):\n\n");
  for (const FixStyle &style : kFixStyles) fprintf(out, "%-32s", style.name);
  fprintf(out, "\n\n* Commands (liggghts-flexnet):\n\ncheck_vars");
  fprintf(out, "\n\nDoc pages: src_plugin/doc/ of liggghts-flexnet.\n\n");
}
