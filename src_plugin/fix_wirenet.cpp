/* ----------------------------------------------------------------------
   liggghts-flexnet: fix wirenet (see doc/fix_wirenet.md).
------------------------------------------------------------------------- */

#include "fix_wirenet.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "rhombic_net.h"

using namespace LAMMPS_NS;

namespace {

void normalise(double v[3])
{
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  v[0] /= len;
  v[1] /= len;
  v[2] /= len;
}

}  // namespace

double FixWirenet::read_number(int narg, char **arg, int &iarg, const char *what)
{
  if (iarg >= narg) {
    std::string msg = std::string("fix wirenet: missing value for '") + what + "'";
    error->all(FLERR, msg.c_str());
  }
  char *end = NULL;
  const double value = std::strtod(arg[iarg], &end);
  if (end == arg[iarg] || *end != '\0') {
    std::string msg = std::string("fix wirenet: '") + what + "' expects a number, got '" + arg[iarg] + "'";
    error->all(FLERR, msg.c_str());
  }
  ++iarg;
  return value;
}

FixWirenet::FixWirenet(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "fix wirenet: needs atom_style granular (per-atom radius and mass)");

  flexnet::RhombicNetSpec spec = {-1.0, -1.0, -1.0, -1.0, 45.0};
  double origin[3] = {0.0, 0.0, 0.0}, normal[3] = {1.0, 0.0, 0.0}, up[3] = {0.0, 0.0, 1.0};
  double diameter = -1.0, density = -1.0;
  int type = 0;
  bool have_origin = false, have_normal = false;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg++];
    if (key == "type") type = static_cast<int>(read_number(narg, arg, iarg, "type"));
    else if (key == "width") spec.width = read_number(narg, arg, iarg, "width");
    else if (key == "height") spec.height = read_number(narg, arg, iarg, "height");
    else if (key == "mesh") spec.mesh = read_number(narg, arg, iarg, "mesh");
    else if (key == "spacing") spec.spacing = read_number(narg, arg, iarg, "spacing");
    else if (key == "angle") spec.alpha_deg = read_number(narg, arg, iarg, "angle");
    else if (key == "diameter") diameter = read_number(narg, arg, iarg, "diameter");
    else if (key == "density") density = read_number(narg, arg, iarg, "density");
    else if (key == "origin" || key == "normal" || key == "up") {
      double *target = key == "origin" ? origin : (key == "normal" ? normal : up);
      for (int k = 0; k < 3; ++k) target[k] = read_number(narg, arg, iarg, key.c_str());
      if (key == "origin") have_origin = true;
      if (key == "normal") have_normal = true;
    } else {
      std::string msg = "fix wirenet: unknown keyword '" + key + "'";
      error->all(FLERR, msg.c_str());
    }
  }

  if (type < 1 || type > atom->ntypes) error->all(FLERR, "fix wirenet: 'type' must be an existing atom type");
  if (!have_origin || !have_normal) error->all(FLERR, "fix wirenet: 'origin' and 'normal' are required");
  if (!(diameter > 0.0)) error->all(FLERR, "fix wirenet: 'diameter' must be given and > 0");
  if (!(density > 0.0)) error->all(FLERR, "fix wirenet: 'density' must be given and > 0");
  const std::string problem = flexnet::check_rhombic_net(spec);
  if (!problem.empty()) error->all(FLERR, ("fix wirenet: " + problem).c_str());

  // Net plane: e_v is 'up' projected on the plane, e_u = e_v x n completes a right-handed frame.
  normalise(normal);
  const double up_n = up[0] * normal[0] + up[1] * normal[1] + up[2] * normal[2];
  double ev[3] = {up[0] - up_n * normal[0], up[1] - up_n * normal[1], up[2] - up_n * normal[2]};
  if (ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2] < 1e-12)
    error->all(FLERR, "fix wirenet: 'up' must not be parallel to 'normal'");
  normalise(ev);
  const double eu[3] = {ev[1] * normal[2] - ev[2] * normal[1], ev[2] * normal[0] - ev[0] * normal[2],
                        ev[0] * normal[1] - ev[1] * normal[0]};

  const flexnet::RhombicNet net = flexnet::build_rhombic_net(spec);
  const double radius = 0.5 * diameter;
  const double mass = density * 4.0 * M_PI / 3.0 * radius * radius * radius;
  const int nlocal_before = atom->nlocal;
  for (size_t i = 0; i < net.u.size(); ++i) {
    double x[3];
    for (int k = 0; k < 3; ++k) x[k] = origin[k] + net.u[i] * eu[k] + net.v[i] * ev[k];
    for (int k = 0; k < 3; ++k)
      if (x[k] < domain->boxlo[k] || x[k] >= domain->boxhi[k])
        error->all(FLERR, "fix wirenet: the net does not fit in the simulation box");
    // Each rank creates the particles inside its own subdomain (half-open, as create_atoms).
    if (x[0] < domain->sublo[0] || x[0] >= domain->subhi[0] || x[1] < domain->sublo[1] ||
        x[1] >= domain->subhi[1] || x[2] < domain->sublo[2] || x[2] >= domain->subhi[2])
      continue;
    atom->avec->create_atom(type, x);
    const int j = atom->nlocal - 1;
    atom->radius[j] = radius;
    atom->rmass[j] = mass;
    atom->mask[j] |= groupbit;
  }

  for (int m = 0; m < modify->nfix; ++m)
    if (modify->fix[m]->create_attribute)
      for (int j = nlocal_before; j < atom->nlocal; ++j) modify->fix[m]->set_arrays(j);

  bigint nlocal = atom->nlocal;
  MPI_Allreduce(&nlocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->tag_enable) atom->tag_extend();
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }

  bigint created_local = atom->nlocal - nlocal_before, created = 0;
  MPI_Allreduce(&created_local, &created, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (created != static_cast<bigint>(net.u.size()))
    error->all(FLERR, "fix wirenet: lost net particles at subdomain boundaries");
  if (comm->me == 0) {
    char line[256];
    snprintf(line, sizeof(line),
             "fix wirenet: created %d particles (%d knots), %d wire segments between neighbours\n",
             static_cast<int>(net.u.size()), static_cast<int>(std::count(net.knot.begin(), net.knot.end(), 1)),
             static_cast<int>(net.bond_i.size()));
    if (screen) fputs(line, screen);
    if (logfile) fputs(line, logfile);
  }
}
