/* ----------------------------------------------------------------------
   liggghts-flexnet: the command check_vars, which stops a deck given a -var
   it never declares (a misspelt name would otherwise run the deck with its
   default). Doc: doc/check_vars.md
------------------------------------------------------------------------- */

#ifndef FLEXNET_CHECK_VARS_H
#define FLEXNET_CHECK_VARS_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace flexnet {

// `check_vars`: an ERROR naming the first -var of the command line that no `variable` command
// of the deck (its -in file and every file it includes) declares, and the nearest one that does.
void check_vars_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

}  // namespace flexnet

#endif
