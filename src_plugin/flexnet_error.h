/* ----------------------------------------------------------------------
   liggghts-flexnet: an error found on one rank only.

   LIGGGHTS 3.8's Error::one prints to the screen without flushing it and
   then calls MPI_Abort, so when the screen is a pipe or a file (mpirun,
   batch jobs, our tests) the message is lost. This prints it to the screen
   and the log file, flushes both, and then aborts as Error::one does.
------------------------------------------------------------------------- */

#ifndef FLEXNET_ERROR_H
#define FLEXNET_ERROR_H

#include <cstdio>
#include "lammps.h"
#include "mpi.h"

namespace flexnet {

inline void error_one(LAMMPS_NS::LAMMPS *lmp, const char *msg)
{
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  FILE *streams[2] = {lmp->screen, lmp->logfile};
  for (int k = 0; k < 2; ++k)
    if (streams[k]) {
      fprintf(streams[k], "ERROR on proc %d: %s\n", me, msg);
      fflush(streams[k]);
    }
  MPI_Abort(lmp->world, 1);
}

}  // namespace flexnet

#endif
