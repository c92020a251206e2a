/* ----------------------------------------------------------------------
   lmp_auto: the stock LIGGGHTS 3.8 program (same switches, same signal
   handling, same output) with liggghts-flexnet's styles registered.
------------------------------------------------------------------------- */

#include <mpi.h>
#include <csignal>
#include <cstring>
#include "lammps.h"
#include "input.h"
#include "signal_handling.h"
#include "flexnet_styles.h"

using namespace LAMMPS_NS;

int main(int argc, char **argv)
{
  // As the stock liggghts main: SIGINT/SIGTERM request a clean stop, SIGUSR1 a restart file.
  struct sigaction int_action, usr1_action;
  std::memset(&int_action, 0, sizeof(int_action));
  std::memset(&usr1_action, 0, sizeof(usr1_action));
  int_action.sa_handler = SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, NULL);
  sigaction(SIGTERM, &int_action, NULL);
  usr1_action.sa_handler = SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, NULL);

  MPI_Init(&argc, &argv);
  LAMMPS *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  flexnet::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
