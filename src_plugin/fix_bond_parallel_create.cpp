/* ----------------------------------------------------------------------
   liggghts-flexnet: making fix bond/parallel's bonds (see
   fix_bond_parallel_create.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_create.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_bond_parallel_args.h"
#include "fix_bond_parallel_store.h"
#include "fix_wirenet.h"
#include "modify.h"
#include "style_io.h"
#include "vec3.h"

namespace flexnet {

namespace {

// read_pair_file's outcomes besides a count of values
const int kCannotOpen = -1;
const int kMalformed = -2;

// Two atom IDs per line, '#' starts a comment; the number of IDs read, or one of the codes.
int read_pair_file(const std::string &path, std::vector<int> &pairs)
{
  std::ifstream in(path.c_str());
  if (!in) return kCannotOpen;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream words(line);
    int a, b;
    std::string rest;
    if (!(words >> a) || !(words >> b) || (words >> rest)) return kMalformed;
    pairs.push_back(a);
    pairs.push_back(b);
  }
  return static_cast<int>(pairs.size());
}

}  // namespace

std::vector<int> bond_pairs(LAMMPS_NS::LAMMPS *lmp, const BondParallelSettings &settings)
{
  LAMMPS_NS::Error *error = lmp->error;
  std::vector<int> pairs;
  if (!settings.source_fix.empty()) {
    LAMMPS_NS::Modify *modify = lmp->modify;
    const int ifix = modify->find_fix(settings.source_fix.c_str());
    if (ifix < 0 || std::strcmp(modify->fix[ifix]->style, "wirenet") != 0)
      error->all(FLERR, ("fix bond/parallel: 'from " + settings.source_fix + "' is not a fix wirenet").c_str());
    return static_cast<LAMMPS_NS::FixWirenet *>(modify->fix[ifix])->bond_tags();
  }
  if (settings.source_file.empty())
    error->all(FLERR, "fix bond/parallel: no bonds: give 'from <fix wirenet ID>' or 'file <pairs>'");
  const std::string &path = settings.source_file;
  int count = 0;
  if (lmp->comm->me == 0) count = read_pair_file(path, pairs);
  MPI_Bcast(&count, 1, MPI_INT, 0, lmp->world);
  if (count == kCannotOpen) error->all(FLERR, ("fix bond/parallel: cannot open bond file " + path).c_str());
  if (count == kMalformed)
    error->all(FLERR, ("fix bond/parallel: bond file " + path + " must hold two atom IDs per line").c_str());
  if (count == 0) error->all(FLERR, ("fix bond/parallel: bond file " + path + " holds no atom pairs").c_str());
  pairs.resize(count);
  MPI_Bcast(&pairs[0], count, MPI_INT, 0, lmp->world);
  return pairs;
}

void create_bonds(LAMMPS_NS::LAMMPS *lmp, BondStore &store, int groupbit, const std::string &group,
                  const std::vector<int> &pairs)
{
  LAMMPS_NS::Atom *atom = lmp->atom;
  LAMMPS_NS::Comm *comm = lmp->comm;
  // Every rank learns the positions of the group's atoms (the net: a few thousand), so that it
  // can give its own atoms the reference length of each bond.
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) {
      mine.push_back(atom->tag[i]);
      for (int k = 0; k < 3; ++k) mine.push_back(atom->x[i][k]);
    }
  int nmine = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, &counts[0], 1, MPI_INT, lmp->world);
  for (int p = 1; p < comm->nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<double> all(offsets.back() + counts.back() + 1);
  MPI_Allgatherv(mine.empty() ? NULL : &mine[0], nmine, MPI_DOUBLE, &all[0], &counts[0], &offsets[0], MPI_DOUBLE,
                 lmp->world);
  int maxtag = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(MPI_IN_PLACE, &maxtag, 1, MPI_INT, MPI_MAX, lmp->world);
  std::vector<int> where(maxtag + 1, -1);
  const int ngroup = (offsets.back() + counts.back()) / 4;
  for (int g = 0; g < ngroup; ++g) where[static_cast<int>(all[4 * g])] = g;

  for (size_t b = 0; b + 1 < pairs.size(); b += 2) {
    const int ends[2] = {pairs[b], pairs[b + 1]};
    for (int e = 0; e < 2; ++e)
      if (ends[e] < 1 || ends[e] > maxtag || where[ends[e]] < 0)
        lmp->error->all(FLERR, format("fix bond/parallel: bond %d-%d: atom %d is not in group %s", ends[0], ends[1],
                                      ends[e], group.c_str())
                                   .c_str());
    if (ends[0] == ends[1])
      lmp->error->all(FLERR, format("fix bond/parallel: bond %d-%d joins an atom to itself", ends[0], ends[1]).c_str());
    const double *xa = &all[4 * where[ends[0]] + 1], *xb = &all[4 * where[ends[1]] + 1];
    double dx[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    lmp->domain->minimum_image(dx);
    const double length = std::sqrt(dot3(dx, dx));
    for (int e = 0; e < 2; ++e) {
      const int i = atom->map(ends[e]);
      if (i < 0 || i >= atom->nlocal) continue;
      if (store.find_slot(i, ends[1 - e]) >= 0)
        error_one(lmp, format("fix bond/parallel: bond %d-%d is listed twice", ends[0], ends[1]));
      if (store.full(i))
        error_one(lmp, format("fix bond/parallel: atom %d has more than %d bonds (raise max_bonds)", ends[e],
                              store.maxbond()));
      store.add(i, ends[1 - e], length);
    }
  }
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit)
      for (int k = 0; k < 3; ++k) store.x0(i)[k] = atom->x[i][k];
}

void count_bonds(LAMMPS_NS::LAMMPS *lmp, const BondStore &store, LAMMPS_NS::bigint &bonds, double &longest)
{
  LAMMPS_NS::Atom *atom = lmp->atom;
  // each bond once: on the rank that owns its lower-ID atom
  LAMMPS_NS::bigint mine = 0;
  double mylongest = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int b = 0; b < store.count(i); ++b) {
      if (atom->tag[i] < store.partner(i, b)) ++mine;
      mylongest = std::max(mylongest, store.state(i, b).length0);
    }
  MPI_Allreduce(&mine, &bonds, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  MPI_Allreduce(&mylongest, &longest, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
}

}  // namespace flexnet
