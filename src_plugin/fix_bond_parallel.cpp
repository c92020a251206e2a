/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel (see fix_bond_parallel.h and
   doc/fix_bond_parallel.md): the style's hooks, which hand the work to its
   parts.
------------------------------------------------------------------------- */

#include "fix_bond_parallel.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_bond_parallel_create.h"
#include "fix_bond_parallel_critical_dt.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "style_io.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// substep auto: the inner step stays below this fraction of the bonds' critical step
const double kAutoFraction = 0.8;
// 'substep auto' refuses to take more sub-steps than this: the steel full-scale net needs 29
// at 2e-5 s; its moduli a factor 1e3 too high (GPa read as MPa) would need about 920.
const int kMaxAutoSubsteps = 500;
const int kStatsValues = 5;

// The arguments after the style's name, once the atom style has been checked.
flexnet::BondParallelSettings settings_from(LAMMPS *lmp, int narg, char **arg)
{
  Atom *atom = lmp->atom;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    lmp->error->all(FLERR, "fix bond/parallel: needs atom_style granular (radius, mass, omega, torque)");
  if (!atom->tag_enable || atom->map_style == 0)
    lmp->error->all(FLERR, "fix bond/parallel: needs atom IDs and an atom map (atom_modify map array)");
  try {
    return flexnet::parse_bond_parallel_args(std::vector<std::string>(arg + 3, arg + narg));
  } catch (const flexnet::ArgError &e) {
    lmp->error->all(FLERR, e.what());
  }
  return flexnet::BondParallelSettings();
}

}  // namespace

FixBondParallel::FixBondParallel(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), settings(settings_from(lmp, narg, arg)), store(settings.maxbond), list(lmp, settings, store),
      ghosts(lmp, this, list), breaks(lmp),
      substeps(lmp, list, store, ghosts, breaks, settings.coupling == flexnet::kCouplingLinear, contact_records()),
      idle(lmp, list), idle_now(false), nsub(1), max_length0(0.0), dt_critical(0.0), stats_step(-1)
{
  for (size_t w = 0; w < settings.warnings.size(); ++w) flexnet::warn(lmp, settings.warnings[w]);

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  vector_flag = 1;
  size_vector = 10;
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = flexnet::BondStore::kOutputColumns;
  peratom_freq = 1;
  local_flag = 1;
  size_local_cols = flexnet::BondList::kLocalColumns;
  local_freq = 1;
  nevery = 1;
  comm_forward = flexnet::NetGhostComm::kForwardSize;
  comm_reverse = 1;  // the ghost communication's flags (NetGhostComm::refresh)
  time_integrate = substepping() ? 1 : 0;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixBondParallel::~FixBondParallel()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
}

int FixBondParallel::setmask()
{
  int mask = PRE_EXCHANGE | PRE_NEIGHBOR | POST_FORCE;
  if (substepping()) mask |= INITIAL_INTEGRATE | FINAL_INTEGRATE;
  return mask;
}

/* Bonds come from the restart file, from a fix wirenet or from a file of ID pairs; this runs
   after the restart data (if any) has been restored. */
void FixBondParallel::post_create()
{
  const bool from_restart = recent_restart != 0;
  if (from_restart && (!settings.source_fix.empty() || !settings.source_file.empty()))
    error->all(FLERR, "fix bond/parallel: the bonds were restored from the restart file; "
                      "drop 'from'/'file' after read_restart");
  if (!from_restart)
    flexnet::create_bonds(lmp, store, groupbit, group->names[igroup], flexnet::bond_pairs(lmp, settings));
  // LIGGGHTS calls set_arrays() for every atom at the first setup after a fix with
  // create_attribute is created; that would erase the bonds just made. Atoms inserted later
  // still get set_arrays().
  just_created = 0;

  bigint bonds = 0;
  flexnet::count_bonds(lmp, store, bonds, max_length0);
  flexnet::print_line(lmp, flexnet::format("fix bond/parallel: %ld bonds %s, longest %g m\n", static_cast<long>(bonds),
                                           from_restart ? "restored from the restart file" : "created", max_length0));
}

void FixBondParallel::init()
{
  if (!comm->ghost_velocity)
    error->all(FLERR, "fix bond/parallel: needs ghost velocities (communicate single vel yes)");
  flexnet::NetMasks masks;
  masks.groupbit = groupbit;
  masks.substep_bit = 0;
  masks.hinge_bit = 0;
  masks.substepping = substepping();
  masks.group = group->names[igroup];
  if (substepping()) {
    const int g = group->find(settings.substep_group.c_str());
    if (g < 0)
      error->all(FLERR, ("fix bond/parallel: substep group '" + settings.substep_group + "' does not exist").c_str());
    masks.substep_bit = group->bitmask[g];
  }
  if (!settings.hinge_group.empty()) {
    const int g = group->find(settings.hinge_group.c_str());
    if (g < 0)
      error->all(FLERR, ("fix bond/parallel: hinges group '" + settings.hinge_group + "' does not exist").c_str());
    masks.hinge_bit = group->bitmask[g];
  }
  list.set_masks(masks);
  if (substepping()) check_integrators();
  if (settings.coupling == flexnet::kCouplingContact) check_contact_coupling(masks.substep_bit);
}

/* 'coupling contact' takes the contacts from the package's contact loop, which has connected
   to this fix in its own init (the pair style's init comes before the fixes'). With newton
   pair on, a contact between two ranks would be evaluated on one only, so the other rank's
   net atom would miss it. */
void FixBondParallel::check_contact_coupling(int substep_bit)
{
  if (!contacts.connected)
    error->all(FLERR, "fix bond/parallel: 'coupling contact' needs pair_style gran model hertz tangential history "
                      "rolling_friction cdt/own with contact_loop flexnet (the loop that records the net's contacts)");
  if (force->newton_pair)
    error->all(FLERR, "fix bond/parallel: 'coupling contact' needs newton off for the pair style");
  contacts.connected = false;  // the pair style connects again at the next init
  contacts.groupbit = substep_bit;
}

/* With sub-stepping this fix integrates the atoms of its substep group and holds its other
   bonded atoms (anchors) still, so no other integrator may move any of them: the bonds of the
   sub-steps would see that atom jump once per time step. */
void FixBondParallel::check_integrators()
{
  const int *mask = atom->mask;
  for (int f = 0; f < modify->nfix; ++f) {
    Fix *other = modify->fix[f];
    if (other == this || !other->time_integrate) continue;
    bigint mine = 0, both = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((mask[i] & other->groupbit) && (mask[i] & groupbit) &&
          ((mask[i] & list.masks().substep_bit) || store.count(i) > 0))
        ++mine;
    MPI_Allreduce(&mine, &both, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (both > 0)
      error->all(FLERR, flexnet::format("fix bond/parallel: %ld bonded atoms are also integrated by fix %s (%s); with "
                                        "'substep' this fix integrates group %s itself and holds its other bonded "
                                        "atoms, so leave them out of fix %s",
                                        static_cast<long>(both), other->id, other->style,
                                        settings.substep_group.c_str(), other->id)
                            .c_str());
  }
}

// The ghost atoms must include every bond partner: the longest bond stretched by half its
// length (comm adds the neighbor skin). A partner beyond that is an error in the bond list.
double FixBondParallel::extend_cut_ghost()
{
  return 1.5 * max_length0;
}

void FixBondParallel::setup(int)
{
  list.flush_states();
  list.build();
  ghosts.refresh();
  const flexnet::CriticalStep critical = flexnet::bond_parallel_critical_dt(lmp, list, ghosts);
  if (!critical.converged && comm->me == 0)
    error->warning(FLERR, "fix bond/parallel: the critical time step's Lanczos iteration did not converge");
  dt_critical = critical.dt;
  stats_step = -1;
  check_time_step();
  // The setup step evaluates the bonds without advancing them: no time has passed.
  flexnet::BondPass pass;
  pass.dt = 0.0;
  pass.time = update->atime;
  pass.rows = true;
  pass.substeps = false;
  list.compute(pass, breaks);
  publish_rows();
}

// The sub-steps of this run, and the time step checked against the bonds' critical step.
void FixBondParallel::check_time_step()
{
  const int request = settings.substep_request;
  nsub = request > 0 ? request : 1;
  if (request < 0) nsub = flexnet::substep_count(update->dt, dt_critical, kAutoFraction);
  // More sub-steps than this is a run that will not end: moduli or masses in the wrong units.
  if (request < 0 && nsub > kMaxAutoSubsteps)
    error->all(FLERR, ("fix bond/parallel: 'substep auto' would need " + std::to_string(nsub) +
                       " sub-steps of time step " + flexnet::fmt(update->dt) + " s for the bonds' critical step " +
                       flexnet::fmt(dt_critical) + " s, more than " + std::to_string(kMaxAutoSubsteps) +
                       ": check the moduli (Pa) and the particles' density (kg/m^3), or shorten the time step")
                          .c_str());
  const double h = update->dt / nsub;
  if (substepping())
    flexnet::print_line(lmp, flexnet::format("fix bond/parallel: critical time step %g s (time step %g s in %d "
                                             "sub-steps of %g s)\n",
                                             dt_critical, update->dt, nsub, h));
  else
    flexnet::print_line(
        lmp, flexnet::format("fix bond/parallel: critical time step %g s (time step %g s)\n", dt_critical, update->dt));
  if (h > dt_critical) {
    const std::string msg =
        substepping()
            ? flexnet::format("fix bond/parallel: sub-step %g s (%g s / %d) exceeds the bonds' critical time step %g s",
                              h, update->dt, nsub, dt_critical)
            : flexnet::format("fix bond/parallel: time step %g s exceeds the bonds' critical time step %g s",
                              update->dt, dt_critical);
    if (settings.dt_error)
      error->all(FLERR, msg.c_str());
    else if (comm->me == 0)
      error->warning(FLERR, msg.c_str());
  }
}

// Time at the end of the step in progress (s).
double FixBondParallel::step_end_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

void FixBondParallel::initial_integrate(int)
{
  // an idle net stays where it is, its bonds' forces those of its last sub-step (post_force)
  idle_now = settings.idle_v > 0.0 && idle.may_skip(groupbit, settings.idle_v, settings.idle_a);
  if (idle_now) return;
  substeps.first_half(nsub, step_end_time(), update->ntimestep == output->next_dump_any);
  publish_rows();
  report_breaks();
}

void FixBondParallel::final_integrate()
{
  if (!idle_now) substeps.second_half(nsub);
}

void FixBondParallel::post_force(int)
{
  stats_step = -1;
  if (!substepping()) {
    flexnet::BondPass pass;
    pass.dt = update->dt;
    pass.time = step_end_time();
    pass.rows = update->ntimestep == output->next_dump_any;
    pass.substeps = false;
    list.compute(pass, breaks);
    if (pass.rows) publish_rows();
    report_breaks();
    return;
  }
  // with sub-stepping the bonds were evaluated in the last sub-step, at these positions
  double **f = atom->f, **torque = atom->torque;
  for (size_t m = 0; m < list.members.size(); ++m) {
    const int i = list.members[m];
    const double *kept = store.bond_force(i);
    for (int k = 0; k < 3; ++k) {
      f[i][k] += kept[k];
      torque[i][k] += kept[3 + k];
    }
  }
}

// The local output (dump local) is the list's rows of its last pass with rows.
void FixBondParallel::publish_rows()
{
  array_local = list.rows();
  size_local_rows = list.rows_filled();
}

void FixBondParallel::report_breaks()
{
  if (!settings.breakable()) return;
  if (breaks.report() > 0) stats_step = -1;
}

void FixBondParallel::pre_neighbor()
{
  list.build();
  if (substepping()) ghosts.refresh();
}

// The bonds' states go back to the per-atom store before anything reads it: before atoms
// migrate or are sorted (pre_exchange, copy_arrays), written to a restart file, reported, or
// at the end of a run.
void FixBondParallel::pre_exchange()
{
  list.flush_states();
}

void FixBondParallel::post_run()
{
  list.flush_states();
  if (settings.idle_v > 0.0 && idle.steps > 0)
    flexnet::print_line(lmp, flexnet::format("fix bond/parallel: the net idled in %ld of this run's %ld steps\n",
                                             static_cast<long>(idle.idle_steps), static_cast<long>(idle.steps)));
  idle.idle_steps = idle.steps = 0;
}

int FixBondParallel::pack_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  return ghosts.pack_forward(n, list_, buf, pbc_flag, pbc);
}

void FixBondParallel::unpack_comm(int n, int first, double *buf)
{
  ghosts.unpack_forward(n, first, buf);
}

int FixBondParallel::pack_reverse_comm(int n, int first, double *buf)
{
  return ghosts.pack_reverse(n, first, buf);
}

void FixBondParallel::unpack_reverse_comm(int n, int *list_, double *buf)
{
  ghosts.unpack_reverse(n, list_, buf);
}

void FixBondParallel::compute_stats()
{
  list.flush_states();
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  double sums[2] = {0.0, 0.0}, maxima[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, where[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; ++i)
    for (int b = 0; b < store.count(i); ++b) {
      if (atom->tag[i] > store.partner(i, b)) continue;
      const int j = list.partner_index(i, b);
      const flexnet::ParallelBondState &s = store.state(i, b);
      double dx[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      double fn, sigma, tau;
      const flexnet::ParallelBondParams p = flexnet::bond_params(settings, s.length0, rmass[i], rmass[j], radius[i],
                                                                 radius[j], list.masks().hinged(mask[i], mask[j]));
      flexnet::parallel_bond_stresses(p, s, flexnet::bond_section(p, radius[i], radius[j]),
                                      std::sqrt(flexnet::dot3(dx, dx)), fn, sigma, tau);
      sums[0] += 1.0;
      sums[1] += flexnet::parallel_bond_energy(p, s, radius[i], radius[j], fn);
      if (fn > maxima[0]) {
        // the bond's centre, dividing the centre line in proportion to the radii
        const double share = radius[i] / (radius[i] + radius[j]);
        for (int k = 0; k < 3; ++k) where[k] = x[i][k] + share * dx[k];
      }
      maxima[0] = std::max(maxima[0], fn);
      maxima[1] = std::max(maxima[1], sigma);
      maxima[2] = std::max(maxima[2], tau);
    }
  double global_sums[2], global_maxima[3];
  MPI_Allreduce(sums, global_sums, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(maxima, global_maxima, 3, MPI_DOUBLE, MPI_MAX, world);
  // where the largest tension is: from the lowest rank that holds it (a bond shared by two
  // ranks is computed identically on both)
  struct {
    double value;
    int rank;
  } mine = {maxima[0], comm->me}, top = {0.0, 0};
  MPI_Allreduce(&mine, &top, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(where, 3, MPI_DOUBLE, top.rank, world);
  stats[0] = global_sums[0];
  stats[1] = breaks.total();
  for (int k = 0; k < 3; ++k) stats[2 + k] = global_sums[0] > 0.0 ? global_maxima[k] : 0.0;
  stats[6] = global_sums[1];
  for (int k = 0; k < 3; ++k) stats[7 + k] = global_sums[0] > 0.0 ? where[k] : 0.0;
  stats_step = update->ntimestep;
}

// 1: intact bonds, 2: broken bonds, 3: max tension (N), 4: max sigma (Pa), 5: max tau (Pa),
// 6: critical time step (s), 7: elastic energy stored in the bonds (J), 8-10: the centre of the
// bond under the largest tension (m)
double FixBondParallel::compute_vector(int n)
{
  if (n == kStatsValues) return dt_critical;
  if (stats_step != update->ntimestep) compute_stats();
  return stats[n];
}

void FixBondParallel::grow_arrays(int nmax)
{
  store.grow(nmax);
  array_atom = store.disp_rows();
}

void FixBondParallel::copy_arrays(int i, int j, int)
{
  list.flush_states();  // at the first copy of a sort or deletion the batch's indices still hold
  store.copy(i, j);
}

void FixBondParallel::set_arrays(int i)
{
  store.clear(i, atom->x[i]);
}

// An atom can migrate between the sub-steps and the post_force that adds their bond forces.
int FixBondParallel::pack_exchange(int i, double *buf)
{
  list.flush_states();
  int m = store.pack(i, buf);
  const double *kept = store.bond_force(i);
  for (int k = 0; k < flexnet::BondStore::kForceValues; ++k) buf[m++] = kept[k];
  return m;
}

int FixBondParallel::unpack_exchange(int i, double *buf)
{
  int m = store.unpack(i, buf);
  double *kept = store.bond_force(i);
  for (int k = 0; k < flexnet::BondStore::kForceValues; ++k) kept[k] = buf[m++];
  return m;
}

int FixBondParallel::pack_restart(int i, double *buf)
{
  list.flush_states();
  // buf[0] is the record's length, as LIGGGHTS's restart format asks
  const int m = store.pack(i, &buf[1]);
  buf[0] = m + 1;
  return m + 1;
}

void FixBondParallel::unpack_restart(int i, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[i][m]);
  const int length = static_cast<int>(extra[i][m]);
  const int bonds = static_cast<int>(extra[i][m + 1]);
  if (bonds > store.maxbond())
    flexnet::error_one(lmp,
                       flexnet::format("fix bond/parallel: atom %d has %d bonds in the restart file; max_bonds is %d",
                                       atom->tag[i], bonds, store.maxbond()));
  // Older restart files have shorter records (BondStore::record_length): without the held
  // forces, the atom holds its forces at the first step; without the peaks too, its peaks start
  // again from the displacement at the restart.
  const int full = flexnet::BondStore::record_length(bonds);
  const bool with_held = length == full;
  const bool with_peaks = with_held || length == full - flexnet::BondStore::kHeldValues;
  store.unpack(i, &extra[i][m + 1], with_peaks, with_held);
  if (!with_peaks) store.restart_peaks(i, atom->x[i]);
  double *kept = store.bond_force(i);
  for (int k = 0; k < flexnet::BondStore::kForceValues; ++k) kept[k] = 0.0;  // setup evaluates the bonds
}

int FixBondParallel::size_restart(int i)
{
  return flexnet::BondStore::record_length(store.count(i));
}

int FixBondParallel::maxsize_restart()
{
  return flexnet::BondStore::record_length(store.maxbond());
}

void FixBondParallel::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list_[1] = {breaks.total()};
  const int size = sizeof(list_);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list_, sizeof(list_), 1, fp);
}

void FixBondParallel::restart(char *buf)
{
  breaks.set_total(reinterpret_cast<double *>(buf)[0]);
}

double FixBondParallel::memory_usage()
{
  return static_cast<double>(store.bytes() + list.bytes());
}

void *FixBondParallel::extract(const char *name, int &dim)
{
  dim = 0;
  if (std::strcmp(name, flexnet::kNetContactsName) != 0) return NULL;
  return contact_records();
}
