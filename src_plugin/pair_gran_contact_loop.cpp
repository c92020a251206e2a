/* ----------------------------------------------------------------------
   liggghts-flexnet: the own contact loop of pair_style gran (see
   pair_gran_contact_loop.h).
------------------------------------------------------------------------- */

#include "liggghts_granular_templates.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>
#include "bond_parallel_substep_kernel.h"
#include "fix.h"
#include "modify.h"
#include "fix_bond_parallel_contacts.h"
#include "pair_gran_contact_loop.h"
#include "pair_gran_contact_loop_kernel.h"
#include "private_access.h"
#include "rolling_model_cdt_own_kernel.h"
#include "style_args.h"

using namespace LAMMPS_NS;
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

namespace {

const char *const kStyle = "pair_style gran";
const char *const kKeyword = "contact_loop";
typedef GranStyle<HERTZ, TANGENTIAL_HISTORY, COHESION_OFF, ROLLING_CDT_OWN, SURFACE_DEFAULT> OwnStyle;
typedef PairStyles::Granular<ContactModel<OwnStyle>> StockLoop;

// A model setting's on/off value as LIGGGHTS's Settings accept it (already checked by them).
bool is_on(const char *value)
{
  return std::strcmp(value, "on") == 0 || std::strcmp(value, "yes") == 0;
}

class GranularContactLoop : public StockLoop {
public:
  GranularContactLoop(LAMMPS *lmp, PairGran *parent, int64_t hash)
      : StockLoop(lmp, parent, hash), lmp_(lmp), own_(true), stop_limit_(true), shear_offset_(-1), Yeff_(NULL),
        Geff_(NULL), betaeff_(NULL), coeffFrict_(NULL), coeffRollFrict_(NULL), f_(NULL), torque_(NULL), v_(NULL),
        omega_(NULL), rmass_(NULL), type_(NULL), mask_(NULL), pg_(NULL), newton_(false), nlocal_(0), frozen_(0),
        stride_(0)
  {
    batch_.n = 0;
    contact_.dt = 0.0;
    contact_.nktv2p = 1.0;
    contact_.update_history = true;
    contact_.tangential_damping = true;
    contact_.limit_force = false;
  }

  // contact_loop flexnet|stock is this class's (own: the old name of flexnet, kept as an
  // alias); the rest goes to the library's models, whose values of the settings the
  // package's loop follows are read here too
  void settings(int nargs, char **args, IContactHistorySetup *hsetup)
  {
    std::vector<char *> rest;
    for (int i = 0; i < nargs; ++i) {
      if (std::strcmp(args[i], kKeyword) != 0) {
        rest.push_back(args[i]);
        continue;
      }
      const char *value = i + 1 < nargs ? args[i + 1] : "";
      const bool package = std::strcmp(value, "flexnet") == 0 || std::strcmp(value, "own") == 0;
      if (!package && std::strcmp(value, "stock") != 0)
        lmp_->error->all(FLERR,
                         flexnet::format("%s: %s must be flexnet or stock, got '%s'", kStyle, kKeyword, value).c_str());
      own_ = package;
      ++i;
    }
    // LIGGGHTS's settings parser reads a keyword's value without checking the count, so a
    // keyword left last without its value ("stopLimit") would read past the arguments; an
    // empty string after them makes that its ERROR naming the keyword instead
    const int nrest = static_cast<int>(rest.size());
    static char kNoValue[] = "";
    rest.push_back(kNoValue);
    StockLoop::settings(nrest, &rest[0], hsetup);
    rest.pop_back();
    // settings of the models that the own loop does not have: the stock loop computes them
    static const char *const kStockOnly[] = {"heating_normal_hertz",    "heating_tangential_history",
                                             "heating_tracking",        "computeElasticPotential",
                                             "computeDissipatedEnergy", "disableNormalWhenBonded"};
    for (size_t i = 0; i + 1 < rest.size(); ++i) {
      const bool on = is_on(rest[i + 1]);
      if (std::strcmp(rest[i], "tangential_damping") == 0) contact_.tangential_damping = on;
      if (std::strcmp(rest[i], "limitForce") == 0) contact_.limit_force = on;
      if (std::strcmp(rest[i], "stopLimit") == 0) stop_limit_ = on;
      for (const char *key : kStockOnly)
        if (std::strcmp(rest[i], key) == 0 && on) stock_only_ = key;
    }
  }

  void init_granular()
  {
    StockLoop::init_granular();
    // the matrices the library's models have just connected to (each init makes them anew)
    PropertyRegistry &registry = lmp_->force->registry;
    Yeff_ = registry.getMatrixProperty("Yeff", kStyle)->data;
    Geff_ = registry.getMatrixProperty("Geff", kStyle)->data;
    betaeff_ = registry.getMatrixProperty("betaeff", kStyle)->data;
    coeffFrict_ = registry.getMatrixProperty("coeffFrict", kStyle)->data;
    coeffRollFrict_ = registry.getMatrixProperty("coeffRollFrict", kStyle)->data;
    // the nets whose contacts this loop records (fix bond/parallel ... coupling contact): the
    // fixes that answer extract(kNetContactsName), fix_bond_parallel_contacts.h
    nets_.clear();
    if (!own_) return;
    Modify *modify = lmp_->modify;
    for (int f = 0; f < modify->nfix; ++f) {
      int dim = 0;
      flexnet::NetContactRecords *net =
          static_cast<flexnet::NetContactRecords *>(modify->fix[f]->extract(flexnet::kNetContactsName, dim));
      if (!net) continue;
      net->connected = true;
      nets_.push_back(net);
    }
  }

  void compute_force(PairGran *pg, int eflag, int vflag, int addflag)
  {
    if (!own_ || !own_loop_applies(pg, eflag, vflag, addflag)) {
      StockLoop::compute_force(pg, eflag, vflag, addflag);
      return;
    }
    pg->evflag = pg->vflag_fdotr = 0;  // as the stock loop sets them without tallies
    own_loop(pg);
  }

private:
  bool own_loop_applies(PairGran *pg, int eflag, int vflag, int addflag)
  {
    if (!stock_only_.empty() || eflag || vflag || (pg->cpl() && addflag) || !pg->computeflag()) return false;
    if (pg->storeContactForces() || pg->storeContactForcesStress() || pg->storeSumDelta() ||
        pg->store_sum_normal_force())
      return false;
    Atom *atom = lmp_->atom;
    if (pg->fr_pair() || !atom->rmass || !atom->sphere_flag || !pg->listgranhistory) return false;
    return lmp_->modify->n_fixes_style("insert/stream/predefined") == 0;
  }

  void read_coefficients(int ntypes)
  {
    const int n = ntypes + 1;
    coefficients_.resize(n * n);
    for (int i = 1; i < n; ++i)
      for (int j = 1; j < n; ++j) {
        flexnet::HertzCoefficients &c = coefficients_[i * n + j];
        c.Yeff = Yeff_[i][j];
        c.Geff = Geff_[i][j];
        c.betaeff = betaeff_[i][j];
        c.mu_s = coeffFrict_[i][j];
        c.mu_r = coeffRollFrict_[i][j];
      }
  }

  void own_loop(PairGran *pg)
  {
    Atom *atom = lmp_->atom;
    const int nlocal = atom->nlocal;
    const int nall = nlocal + atom->nghost;
    // per-atom arrays are contiguous rows (memory->create): index them from their first row
    f_ = nall ? atom->f[0] : NULL;
    torque_ = nall ? atom->torque[0] : NULL;
    v_ = nall ? atom->v[0] : NULL;
    omega_ = nall ? atom->omega[0] : NULL;
    rmass_ = atom->rmass;
    type_ = atom->type;
    mask_ = atom->mask;
    for (size_t n = 0; n < nets_.size(); ++n) nets_[n]->begin(lmp_->update->ntimestep);
    pg_ = pg;
    newton_ = lmp_->force->newton_pair;
    nlocal_ = nlocal;
    frozen_ = pg->freeze_group_bit();
    stride_ = atom->ntypes + 1;
    const int dnum = pg->dnum();
    const double factor = lmp_->neighbor->contactDistanceFactor;
    const double close_sq = factor * factor;
    // the tangential spring's place among the history values the models added
    if (shear_offset_ < 0) shear_offset_ = flexnet::history_offset(pg, "shearx");
    if (shear_offset_ < 0) lmp_->error->all(FLERR, flexnet::format("%s: no tangential history", kStyle).c_str());

    contact_.dt = lmp_->update->dt;
    contact_.nktv2p = lmp_->force->nktv2p;
    contact_.update_history = pg->shearupdate();
    read_coefficients(atom->ntypes);
    // each atom's sphere for the overlap test, and its spin state once for all its contacts
    // (Eq. (3) of the paper)
    spheres_.resize(nall);
    spins_.resize(nall);
    if (nall) {
      flexnet::pack_spheres(nall, atom->x[0], atom->radius, &spheres_[0]);
      flexnet::spin_states(nall, omega_, rmass_, atom->radius, lmp_->update->dt, stop_limit_, &spins_[0]);
    }

    NeighList *const list = pg->list;
    const int inum = list->inum;
    int **const first_flags = pg->listgranhistory->firstneigh;
    double **const first_history = pg->listgranhistory->firstdouble;
    // within the contact distance factor but apart, the models' surfacesClose resets a pair's
    // tangential spring: those pairs are found with the touching ones (a factor of 1: none)
    const bool close_pairs = close_sq > 1.0;
    const double reach_sq = close_pairs ? close_sq : 1.0;
    batch_.n = 0;
    for (int ii = 0; ii < inum; ++ii) {
      const int i = list->ilist[ii];
      const flexnet::Sphere &si = spheres_[i];
      const int *const jlist = list->firstneigh[i];
      int *const flags = first_flags[i];
      double *const history = first_history[i] + shear_offset_;
      const int jnum = list->numneigh[i];
      if (jnum > static_cast<int>(found_.size())) {
        found_.resize(jnum);
        found_rsq_.resize(jnum);
      }
      const int nfound =
          flexnet::neighbours_within(si, &spheres_[0], jlist, jnum, NEIGHMASK, reach_sq, &found_[0], &found_rsq_[0]);
      for (int t = 0; t < nfound; ++t) {
        const int jj = found_[t];
        const int j = jlist[jj] & NEIGHMASK;
        const double rsq = found_rsq_[t];
        double *const shear = &history[dnum * jj];
        if (close_pairs) {
          // near but apart: the spring reset, no contact
          const double radsum = si.radius + spheres_[j].radius;
          if (rsq >= radsum * radsum) {
            flags[jj] |= CONTACT_NORMAL_MODEL;
            flags[jj] &= ~CONTACT_TANGENTIAL_MODEL;
            shear[0] = shear[1] = shear[2] = 0.0;
            continue;
          }
        }
        add_contact(i, j, rsq, flags[jj], shear);
      }
    }
    flush();
  }

  // a contact of atoms i and j (their spheres overlap, at squared distance rsq) into the batch,
  // side by side with the others, with its flags and its tangential spring
  void add_contact(int i, int j, double rsq, int &flags, double *shear)
  {
    flags |= CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL;
    const flexnet::Sphere &si = spheres_[i], &sj = spheres_[j];
    flexnet::ContactBatch &b = batch_;
    const int k = b.n++;
    b.dx[k] = si.x[0] - sj.x[0];
    b.dy[k] = si.x[1] - sj.x[1];
    b.dz[k] = si.x[2] - sj.x[2];
    b.rsq[k] = rsq;
    b.radi[k] = si.radius;
    b.radj[k] = sj.radius;
    b.vrx[k] = v_[3 * i] - v_[3 * j];
    b.vry[k] = v_[3 * i + 1] - v_[3 * j + 1];
    b.vrz[k] = v_[3 * i + 2] - v_[3 * j + 2];
    b.wix[k] = omega_[3 * i];
    b.wiy[k] = omega_[3 * i + 1];
    b.wiz[k] = omega_[3 * i + 2];
    b.wjx[k] = omega_[3 * j];
    b.wjy[k] = omega_[3 * j + 1];
    b.wjz[k] = omega_[3 * j + 2];
    const double mi = rmass_[i], mj = rmass_[j];
    double meff = mi * mj / (mi + mj);
    if (mask_[i] & frozen_) meff = mj;
    if (mask_[j] & frozen_) meff = mi;
    b.meff[k] = meff;
    const flexnet::HertzCoefficients &c = coefficients_[type_[i] * stride_ + type_[j]];
    b.Yeff[k] = c.Yeff;
    b.Geff[k] = c.Geff;
    b.betaeff[k] = c.betaeff;
    b.mu_s[k] = c.mu_s;
    b.mu_r[k] = c.mu_r;
    const flexnet::SpinState &spin_i = spins_[i], &spin_j = spins_[j];
    b.aix[k] = spin_i.against[0];
    b.aiy[k] = spin_i.against[1];
    b.aiz[k] = spin_i.against[2];
    b.capi[k] = spin_i.cap;
    b.ajx[k] = spin_j.against[0];
    b.ajy[k] = spin_j.against[1];
    b.ajz[k] = spin_j.against[2];
    b.capj[k] = spin_j.cap;
    b.shx[k] = shear[0];
    b.shy[k] = shear[1];
    b.shz[k] = shear[2];
    atoms_i_[k] = i;
    atoms_j_[k] = j;
    springs_[k] = shear;
    if (b.n == flexnet::kContactBatch) flush();
  }

  // the batch's contact law, then its results added to the atoms in the contacts' order (the
  // stock loop's order, so that the sums are the same)
  void flush()
  {
    flexnet::ContactBatch &b = batch_;
    if (!b.n) return;
    flexnet::hertz_history_batch(b, contact_);
    for (int k = 0; k < b.n; ++k) {
      double *const shear = springs_[k];
      shear[0] = b.shx[k];
      shear[1] = b.shy[k];
      shear[2] = b.shz[k];
      const int i = atoms_i_[k], j = atoms_j_[k];
      const double relax_i = pg_->relax(i);
      f_[3 * i] += relax_i * b.fx[k];
      f_[3 * i + 1] += relax_i * b.fy[k];
      f_[3 * i + 2] += relax_i * b.fz[k];
      torque_[3 * i] += relax_i * b.tix[k];
      torque_[3 * i + 1] += relax_i * b.tiy[k];
      torque_[3 * i + 2] += relax_i * b.tiz[k];
      if (newton_ || j < nlocal_) {
        const double relax_j = pg_->relax(j);
        f_[3 * j] += relax_j * -b.fx[k];
        f_[3 * j + 1] += relax_j * -b.fy[k];
        f_[3 * j + 2] += relax_j * -b.fz[k];
        torque_[3 * j] += relax_j * b.tjx[k];
        torque_[3 * j + 1] += relax_j * b.tjy[k];
        torque_[3 * j + 2] += relax_j * b.tjz[k];
      }
    }
    if (!nets_.empty()) record_net_contacts();
    b.n = 0;
  }

  // 'coupling contact': each contact of a net atom with an atom of no net, recorded for the net
  // atom (newton off, so a local atom's contacts with ghosts are all on its own rank)
  void record_net_contacts()
  {
    const flexnet::ContactBatch &b = batch_;
    for (size_t n = 0; n < nets_.size(); ++n) {
      flexnet::NetContactRecords &net = *nets_[n];
      for (int k = 0; k < b.n; ++k) {
        const int i = atoms_i_[k], j = atoms_j_[k];
        const bool net_i = (mask_[i] & net.groupbit) != 0;
        const bool net_j = (mask_[j] & net.groupbit) != 0;
        if (net_i == net_j || (net_j && j >= nlocal_)) continue;
        flexnet::HertzCoefficients c;
        c.Yeff = b.Yeff[k];
        c.Geff = b.Geff[k];
        c.betaeff = b.betaeff[k];
        c.mu_s = b.mu_s[k];
        c.mu_r = b.mu_r[k];
        const flexnet::ContactState state =
            flexnet::hertz_contact_state(b.rsq[k], b.radi[k], b.radj[k], c, b.meff[k], contact_.nktv2p,
                                         b.slip[k] != 0.0, contact_.tangential_damping);
        // the normal from the grain to the net atom, and the contact's force on the net atom
        const double sign = net_i ? 1.0 : -1.0;
        const double rinv = sign / std::sqrt(b.rsq[k]);
        const double e[3] = {b.dx[k] * rinv, b.dy[k] * rinv, b.dz[k] * rinv};
        const double f0[3] = {sign * b.fx[k], sign * b.fy[k], sign * b.fz[k]};
        // the grain moves on at its velocity of this evaluation, v(t - dt/2) (its change over
        // the step, dt a, is left out: that drift's error is of second order in dt)
        const int self = net_i ? i : j, other = net_i ? j : i;
        flexnet::make_contact_record(net.add(self), e, state.deltan, state.hertz, state.cn, state.kt, state.ct,
                                     v_ + 3 * other, v_ + 3 * self, f0);
      }
    }
  }

  LAMMPS *lmp_;             // the library's template keeps its own pointers private
  bool own_;                // contact_loop flexnet (default; own, its old name) or stock
  std::string stock_only_;  // a setting switched on that only the stock loop computes
  flexnet::ContactSettings contact_;
  bool stop_limit_;  // rolling_friction cdt/own's stopLimit
  int shear_offset_;
  double **Yeff_, **Geff_, **betaeff_, **coeffFrict_, **coeffRollFrict_;
  // the matrices' values per pair of types, indexed itype * (ntypes + 1) + jtype
  std::vector<flexnet::HertzCoefficients> coefficients_;
  // every local and ghost atom's sphere and spin state, per step
  std::vector<flexnet::Sphere> spheres_;
  std::vector<flexnet::SpinState> spins_;
  // an atom's neighbours within reach (their places in its list) and their squared distances
  std::vector<int> found_;
  std::vector<double> found_rsq_;
  // the batch of contacts on its way through the contact law, with each contact's atoms and
  // spring; and, for the pass, what flush() adds the results to
  flexnet::ContactBatch batch_;
  int atoms_i_[flexnet::kContactBatch], atoms_j_[flexnet::kContactBatch];
  double *springs_[flexnet::kContactBatch];
  double *f_, *torque_;
  const double *v_, *omega_, *rmass_;
  const int *type_, *mask_;
  std::vector<flexnet::NetContactRecords *> nets_;
  PairGran *pg_;
  bool newton_;
  int nlocal_;
  int frozen_;  // the freeze group's bit: a frozen particle's contacts use the other's mass
  int stride_;  // ntypes + 1, the coefficients' row length
};

}  // namespace

PairStyles::IGranularPairStyle *flexnet::create_pair_gran_contact_loop(LAMMPS *lmp, PairGran *parent, int64_t hash)
{
  return new GranularContactLoop(lmp, parent, hash);
}
