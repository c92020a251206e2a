/* ----------------------------------------------------------------------
   liggghts-flexnet: fix wirenet (see doc/fix_wirenet.md).
------------------------------------------------------------------------- */

#include "fix_wirenet.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>
#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "fix_wirenet_args.h"
#include "fix_wirenet_kernel.h"
#include "style_io.h"
#include "vec3.h"

using namespace LAMMPS_NS;

FixWirenet::FixWirenet(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "fix wirenet: needs atom_style granular (per-atom radius and mass)");
  // As create_atoms: new atoms would lack the per-atom state that the restart file's fixes
  // (fix bond/parallel's bonds) are about to restore; the net is in the file already.
  if (modify->nfix_restart_peratom)
    error->all(FLERR, "fix wirenet: cannot create the net after read_restart: the restart file "
                      "holds the net's particles, groups and bonds already (drop this command)");

  flexnet::WirenetSettings settings;
  try {
    settings = flexnet::parse_wirenet_args(std::vector<std::string>(arg + 3, arg + narg), atom->ntypes);
  } catch (const flexnet::ArgError &e) {
    error->all(FLERR, e.what());
  }
  for (size_t w = 0; w < settings.warnings.size(); ++w) flexnet::warn(lmp, settings.warnings[w]);
  const flexnet::RhombicNetSpec &spec = settings.spec;
  double eu[3], ev[3];
  flexnet::wirenet_frame(settings, eu, ev);

  // The rectangle's corners first, so that a net in the wrong units is not built at all.
  for (int corner = 0; corner < 4; ++corner) {
    double x[3];
    flexnet::wirenet_point(settings, eu, ev, (corner & 1) ? spec.width : 0.0, (corner & 2) ? spec.height : 0.0, x);
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const double slack = 1e-9 * (domain->boxhi[k] - domain->boxlo[k]);
      inside = inside && x[k] >= domain->boxlo[k] - slack && x[k] <= domain->boxhi[k] + slack;
    }
    if (!inside)
      error->all(FLERR,
                 ("fix wirenet: the net does not fit in the simulation box: its corner at " + flexnet::fmt(x[0]) + " " +
                  flexnet::fmt(x[1]) + " " + flexnet::fmt(x[2]) + " m (origin, width, height, gap; lengths are in m)")
                     .c_str());
  }
  const flexnet::RhombicNet net = flexnet::build_rhombic_net(spec);
  const std::string degenerate = flexnet::check_built_net(spec, net);
  if (!degenerate.empty()) error->all(FLERR, ("fix wirenet: " + degenerate).c_str());
  const double radius = 0.5 * settings.diameter;
  const double mass = settings.density * 4.0 * M_PI / 3.0 * radius * radius * radius;

  // The net's atom IDs follow its topology (first ID + index), whatever the rank count, so
  // that runs on different numbers of ranks can be compared atom by atom.
  int maxtag = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(MPI_IN_PLACE, &maxtag, 1, MPI_INT, MPI_MAX, world);

  const int nlocal_before = atom->nlocal;
  std::vector<int> anchored, knots;
  for (size_t i = 0; i < net.u.size(); ++i) {
    double x[3];
    flexnet::wirenet_point(settings, eu, ev, net.u[i], net.v[i], x);
    for (int k = 0; k < 3; ++k)
      if (x[k] < domain->boxlo[k] || x[k] >= domain->boxhi[k])
        error->all(FLERR, "fix wirenet: the net does not fit in the simulation box");
    // Each rank creates the particles inside its own subdomain (half-open, as create_atoms).
    if (x[0] < domain->sublo[0] || x[0] >= domain->subhi[0] || x[1] < domain->sublo[1] || x[1] >= domain->subhi[1] ||
        x[2] < domain->sublo[2] || x[2] >= domain->subhi[2])
      continue;
    atom->avec->create_atom(settings.type, x);
    const int j = atom->nlocal - 1;
    atom->tag[j] = maxtag + 1 + static_cast<int>(i);
    atom->radius[j] = radius;
    atom->rmass[j] = mass;
    atom->mask[j] |= groupbit;
    anchored.push_back(settings.anchored(net.edges[i]) ? 1 : 0);
    knots.push_back(net.knot[i]);
  }

  for (int m = 0; m < modify->nfix; ++m)
    if (modify->fix[m]->create_attribute)
      for (int j = nlocal_before; j < atom->nlocal; ++j) modify->fix[m]->set_arrays(j);

  bigint nlocal = atom->nlocal;
  MPI_Allreduce(&nlocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }

  bigint created_local = atom->nlocal - nlocal_before, created = 0;
  MPI_Allreduce(&created_local, &created, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (created != static_cast<bigint>(net.u.size()))
    error->all(FLERR, "fix wirenet: lost net particles at subdomain boundaries");

  // Groups ID_anchored (held by the supporting structure), ID_free (to be integrated) and
  // ID_knots (where the wires cross: fix bond/parallel's 'hinges' turns them into pins).
  std::vector<int> flag_anchored(atom->nlocal, 0), flag_free(atom->nlocal, 0), flag_knot(atom->nlocal, 0);
  for (size_t k = 0; k < anchored.size(); ++k) {
    flag_anchored[nlocal_before + k] = anchored[k];
    flag_free[nlocal_before + k] = 1 - anchored[k];
    flag_knot[nlocal_before + k] = knots[k];
  }
  group->create((std::string(id) + "_anchored").c_str(), flag_anchored.empty() ? NULL : &flag_anchored[0]);
  group->create((std::string(id) + "_free").c_str(), flag_free.empty() ? NULL : &flag_free[0]);
  group->create((std::string(id) + "_knots").c_str(), flag_knot.empty() ? NULL : &flag_knot[0]);
  int anchored_local = static_cast<int>(std::count(anchored.begin(), anchored.end(), 1)), anchored_total = 0;
  MPI_Allreduce(&anchored_local, &anchored_total, 1, MPI_INT, MPI_SUM, world);

  for (size_t b = 0; b < net.bond_i.size(); ++b) {
    bonds.push_back(maxtag + 1 + net.bond_i[b]);
    bonds.push_back(maxtag + 1 + net.bond_j[b]);
  }

  flexnet::print_line(lmp, flexnet::format("fix wirenet: created %d particles (%d knots, %d anchored in group "
                                           "%s_anchored), %d wire segments between neighbours, atom IDs %d-%d\n",
                                           static_cast<int>(net.u.size()),
                                           static_cast<int>(std::count(net.knot.begin(), net.knot.end(), 1)),
                                           anchored_total, id, static_cast<int>(net.bond_i.size()), maxtag + 1,
                                           maxtag + static_cast<int>(net.u.size())));
}
