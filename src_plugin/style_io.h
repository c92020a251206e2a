/* ----------------------------------------------------------------------
   liggghts-flexnet: what the package's styles share for talking to the
   user: a numeric argument read or a LIGGGHTS error (style_args.h does the
   reading), a line printed from rank 0, a warning, and an error found on
   one rank only.

   LIGGGHTS 3.8's Error::one prints to the screen without flushing it and
   then calls MPI_Abort, so when the screen is a pipe or a file (mpirun,
   batch jobs, our tests) the message is lost. error_one prints it to the
   screen and the log file, flushes both, and then aborts as Error::one does.
------------------------------------------------------------------------- */

#ifndef FLEXNET_STYLE_IO_H
#define FLEXNET_STYLE_IO_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include "error.h"
#include "style_args.h"
#include "lammps.h"
#include "mpi.h"

namespace flexnet {

/* One value at arg[iarg] read by an ArgReader's member `read` (then iarg moves past it), or a
   LIGGGHTS error with the reader's message. */
template <class Value, class Read>
inline Value read_arg(LAMMPS_NS::Error *error, const char *style, int narg, char **arg, int &iarg, Read read)
{
  ArgReader reader(style, std::vector<std::string>(arg + iarg, arg + (iarg < narg ? narg : iarg)));
  try {
    const Value value = read(reader);
    ++iarg;
    return value;
  } catch (const ArgError &e) {
    error->all(FLERR, e.what());
  }
  return Value();
}

// A number, or an error naming the style, the keyword `what` and the bad value (ArgReader::number).
inline double number_arg(LAMMPS_NS::Error *error, const char *style, int narg, char **arg, int &iarg, const char *what,
                         NumberBound bound = ANY_NUMBER)
{
  return read_arg<double>(error, style, narg, arg, iarg, [&](ArgReader &reader) { return reader.number(what, bound); });
}

// A whole number of at least `lowest`, or an error (ArgReader::integer).
inline int integer_arg(LAMMPS_NS::Error *error, const char *style, int narg, char **arg, int &iarg, const char *what,
                       int lowest)
{
  return read_arg<int>(error, style, narg, arg, iarg, [&](ArgReader &reader) { return reader.integer(what, lowest); });
}

// Prints a line (ending in a newline) on the screen and in the log, from rank 0 only.
inline void print_line(LAMMPS_NS::LAMMPS *lmp, const char *line)
{
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  if (me != 0) return;
  if (lmp->screen) fputs(line, lmp->screen);
  if (lmp->logfile) fputs(line, lmp->logfile);
}

// A LIGGGHTS WARNING (screen and log), from rank 0 only: for input that is legal but very
// likely a mistake.
inline void warn(LAMMPS_NS::LAMMPS *lmp, const std::string &msg)
{
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  if (me == 0) lmp->error->warning(FLERR, msg.c_str());
}

inline void print_line(LAMMPS_NS::LAMMPS *lmp, const std::string &line)
{
  print_line(lmp, line.c_str());
}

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

inline void error_one(LAMMPS_NS::LAMMPS *lmp, const std::string &msg)
{
  error_one(lmp, msg.c_str());
}

}  // namespace flexnet

#endif
