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

  flexnet::RhombicNetSpec spec = {-1.0, -1.0, -1.0, -1.0, 45.0};
  double origin[3] = {0.0, 0.0, 0.0}, normal[3] = {1.0, 0.0, 0.0}, up[3] = {0.0, 0.0, 1.0};
  double diameter = -1.0, density = -1.0;
  double gap = 0.0;
  int type = 0, anchor_mask = 0;
  bool have_origin = false, have_normal = false, anchor_all = false;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg++];
    if (key == "type")
      type = flexnet::integer_arg(error, "wirenet", narg, arg, iarg, "type", 1);
    else if (key == "width")
      spec.width = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "width");
    else if (key == "height")
      spec.height = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "height");
    else if (key == "mesh")
      spec.mesh = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "mesh");
    else if (key == "spacing")
      spec.spacing = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "spacing");
    else if (key == "angle")
      spec.alpha_deg = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "angle");
    else if (key == "diameter")
      diameter = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "diameter");
    else if (key == "density")
      density = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "density");
    else if (key == "gap")
      gap = flexnet::number_arg(error, "wirenet", narg, arg, iarg, "gap");
    else if (key == "anchor") {
      // anchor none | all | one or more of left right bottom top
      int words = 0;
      for (; iarg < narg; ++iarg, ++words) {
        const std::string edge = arg[iarg];
        if (edge == "left")
          anchor_mask |= flexnet::EDGE_LEFT;
        else if (edge == "right")
          anchor_mask |= flexnet::EDGE_RIGHT;
        else if (edge == "bottom")
          anchor_mask |= flexnet::EDGE_BOTTOM;
        else if (edge == "top")
          anchor_mask |= flexnet::EDGE_TOP;
        else if (edge == "all" && words == 0)
          anchor_all = true;
        else if (edge == "none" && words == 0)
          anchor_mask = 0;
        else
          break;
        if (edge == "all" || edge == "none") {
          ++iarg;
          ++words;
          break;
        }
      }
      if (words == 0)
        error->all(FLERR, "fix wirenet: 'anchor' expects none, all, or edges among left right bottom top");
    } else if (key == "origin" || key == "normal" || key == "up") {
      double *target = key == "origin" ? origin : (key == "normal" ? normal : up);
      for (int k = 0; k < 3; ++k) target[k] = flexnet::number_arg(error, "wirenet", narg, arg, iarg, key.c_str());
      if (key == "origin") have_origin = true;
      if (key == "normal") have_normal = true;
    } else {
      std::string msg = "fix wirenet: unknown keyword '" + key + "'";
      error->all(FLERR, msg.c_str());
    }
  }

  if (type < 1 || type > atom->ntypes)
    error->all(FLERR, ("fix wirenet: 'type' must be an existing atom type (1-" + std::to_string(atom->ntypes) +
                       "), got " + std::to_string(type))
                          .c_str());
  if (!have_origin || !have_normal) error->all(FLERR, "fix wirenet: 'origin' and 'normal' are required");
  if (!(diameter > 0.0)) error->all(FLERR, "fix wirenet: 'diameter' must be given and > 0");
  if (!(density > 0.0)) error->all(FLERR, "fix wirenet: 'density' must be given and > 0");
  if (!(gap >= 0.0)) error->all(FLERR, "fix wirenet: 'gap' must be >= 0");
  if (!(density >= 100.0 && density <= 30000.0))
    flexnet::warn(lmp, "fix wirenet: density " + flexnet::fmt(density) + " is not a solid's in kg/m^3 (steel: 7850)");
  const std::string problem = flexnet::check_rhombic_net(spec);
  if (!problem.empty()) error->all(FLERR, ("fix wirenet: " + problem).c_str());
  std::string warning;
  const std::string size_problem = flexnet::check_wire_particles(spec, diameter, warning);
  if (!size_problem.empty()) error->all(FLERR, ("fix wirenet: " + size_problem).c_str());
  if (!warning.empty()) flexnet::warn(lmp, "fix wirenet: " + warning);
  for (int k = 0; k < 2; ++k) {
    const double *w = k == 0 ? normal : up;
    if (!(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 0.0))
      error->all(FLERR, k == 0 ? "fix wirenet: 'normal' must not be the zero vector"
                               : "fix wirenet: 'up' must not be the zero vector");
  }

  // Net plane: e_v is 'up' projected on the plane, e_u = e_v x n completes a right-handed frame.
  flexnet::normalise3(normal);
  const double up_n = up[0] * normal[0] + up[1] * normal[1] + up[2] * normal[2];
  double ev[3] = {up[0] - up_n * normal[0], up[1] - up_n * normal[1], up[2] - up_n * normal[2]};
  if (ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2] < 1e-12)
    error->all(FLERR, "fix wirenet: 'up' must not be parallel to 'normal'");
  flexnet::normalise3(ev);
  const double eu[3] = {ev[1] * normal[2] - ev[2] * normal[1], ev[2] * normal[0] - ev[0] * normal[2],
                        ev[0] * normal[1] - ev[1] * normal[0]};

  // The rectangle's corners first, so that a net in the wrong units is not built at all.
  for (int corner = 0; corner < 4; ++corner) {
    const double cu = (corner & 1) ? spec.width : 0.0, cv = gap + ((corner & 2) ? spec.height : 0.0);
    double x[3];
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      x[k] = origin[k] + cu * eu[k] + cv * ev[k];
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
  const double radius = 0.5 * diameter;
  const double mass = density * 4.0 * M_PI / 3.0 * radius * radius * radius;

  // The net's atom IDs follow its topology (first ID + index), whatever the rank count, so
  // that runs on different numbers of ranks can be compared atom by atom.
  int maxtag = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(MPI_IN_PLACE, &maxtag, 1, MPI_INT, MPI_MAX, world);

  const int nlocal_before = atom->nlocal;
  std::vector<int> anchored;
  for (size_t i = 0; i < net.u.size(); ++i) {
    double x[3];
    for (int k = 0; k < 3; ++k) x[k] = origin[k] + net.u[i] * eu[k] + (gap + net.v[i]) * ev[k];
    for (int k = 0; k < 3; ++k)
      if (x[k] < domain->boxlo[k] || x[k] >= domain->boxhi[k])
        error->all(FLERR, "fix wirenet: the net does not fit in the simulation box");
    // Each rank creates the particles inside its own subdomain (half-open, as create_atoms).
    if (x[0] < domain->sublo[0] || x[0] >= domain->subhi[0] || x[1] < domain->sublo[1] || x[1] >= domain->subhi[1] ||
        x[2] < domain->sublo[2] || x[2] >= domain->subhi[2])
      continue;
    atom->avec->create_atom(type, x);
    const int j = atom->nlocal - 1;
    atom->tag[j] = maxtag + 1 + static_cast<int>(i);
    atom->radius[j] = radius;
    atom->rmass[j] = mass;
    atom->mask[j] |= groupbit;
    anchored.push_back(anchor_all || (net.edges[i] & anchor_mask) ? 1 : 0);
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

  // Groups ID_anchored (held by the supporting structure) and ID_free (to be integrated).
  std::vector<int> flag_anchored(atom->nlocal, 0), flag_free(atom->nlocal, 0);
  for (size_t k = 0; k < anchored.size(); ++k) {
    flag_anchored[nlocal_before + k] = anchored[k];
    flag_free[nlocal_before + k] = 1 - anchored[k];
  }
  group->create((std::string(id) + "_anchored").c_str(), flag_anchored.empty() ? NULL : &flag_anchored[0]);
  group->create((std::string(id) + "_free").c_str(), flag_free.empty() ? NULL : &flag_free[0]);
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
