/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's sub-steps (see
   fix_bond_parallel_substep.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_substep.h"

#include <algorithm>
#include <utility>

#include "atom.h"
#include "bond_parallel_substep_kernel.h"
#include "fix_bond_parallel_comm.h"
#include "fix_bond_parallel_contacts.h"
#include "fix_bond_parallel_list.h"
#include "force.h"
#include "sphere.h"
#include "update.h"

namespace flexnet {

void NetSubsteps::first_half(int nsub, double t_end, bool rows)
{
  list_.copy_net_in();
  double **f = atom->f, **torque = atom->torque;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const double h = update->dt / nsub;
  const double dtf = 0.5 * h * force->ftm2v;
  const double dtfrotate = dtf / (list_.inertia() * kSphereInertia);  // keyword 'inertia'
  const int nmove = list_.nmoving;
  const std::vector<int> &members = list_.members;
  double *const x = list_.net_x.empty() ? NULL : &list_.net_x[0];
  double *const v = list_.net_v.empty() ? NULL : &list_.net_v[0];
  double *const omega = list_.net_omega.empty() ? NULL : &list_.net_omega[0];

  // each atom's two kicks of the sub-steps after the first (dt/m and dt/I of a whole
  // sub-step), once per component
  const size_t nvalues = 3 * static_cast<size_t>(nmove);
  kick_v_.resize(nvalues);
  kick_w_.resize(nvalues);
  for (int m = 0; m < nmove; ++m) {
    const int i = members[m];
    const double kv = 2.0 * dtf / rmass[i];
    const double kw = 2.0 * dtfrotate / (radius[i] * radius[i] * rmass[i]);
    for (int k = 0; k < 3; ++k) {
      kick_v_[3 * m + k] = kv;
      kick_w_[3 * m + k] = kw;
    }
  }
  hold_forces(update->ntimestep, nsub);
  if (contacts_) gather_contacts(update->ntimestep - 1);

  for (int sub = 0; sub < nsub; ++sub) {
    if (sub == 0) {
      // half kick with the last total force, drift (fix nve/sphere's operations)
      for (int m = 0; m < nmove; ++m) {
        const int i = members[m];
        double *xp = x + 3 * m, *vp = v + 3 * m, *wp = omega + 3 * m;
        const double dtfm = dtf / rmass[i];
        for (int k = 0; k < 3; ++k) vp[k] += dtfm * f[i][k];
        for (int k = 0; k < 3; ++k) xp[k] += h * vp[k];
        const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
        for (int k = 0; k < 3; ++k) wp[k] += dtirotate * torque[i][k];
      }
    } else if (nmove > 0) {
      if (!contact_m_.empty()) contact_forces(sub * h);
      // the closing half kick of the last sub-step and the opening one of this, then drift
      substep_kick_drift(static_cast<int>(nvalues), h, &kick_v_[0], &kick_w_[0], &held_f_[0], &held_t_[0], &rate_f_[0],
                         &rate_t_[0], sub, &list_.member_f[0], &list_.member_t[0], x, v, omega);
    }
    comm_.forward();
    BondPass pass;
    pass.dt = h;
    pass.time = t_end - (nsub - 1 - sub) * h;
    pass.rows = rows && sub == nsub - 1;
    pass.substeps = true;
    list_.compute(pass, breaks_);
  }
  list_.copy_net_out(false);
}

void NetSubsteps::hold_forces(long long step, int nsub)
{
  double **f = atom->f, **torque = atom->torque;
  const int nmove = list_.nmoving;
  const size_t nvalues = 3 * static_cast<size_t>(nmove);
  held_f_.resize(nvalues);
  held_t_.resize(nvalues);
  rate_f_.assign(nvalues, 0.0);
  rate_t_.assign(nvalues, 0.0);
  // the change over a step, F0 - F(t0 - dt), in nsub equal parts
  const double per_substep = 1.0 / nsub;
  for (int m = 0; m < nmove; ++m) {
    const int i = list_.members[m];
    double *last = store_.held_force(i);
    // the step before was sub-stepped: its held forces give the rate (a restart file keeps
    // them, so a restarted run continues as the uninterrupted one)
    const bool rate = linear_ && store_.held_step(i) == step - 1;
    for (int k = 0; k < 3; ++k) {
      // the other forces: this step's total less the bonds' share
      const double fk = f[i][k] - list_.member_f[3 * m + k];
      const double tk = torque[i][k] - list_.member_t[3 * m + k];
      held_f_[3 * m + k] = fk;
      held_t_[3 * m + k] = tk;
      store_.output(i)[BondStore::kOtherForceColumn + k] = fk;
      if (rate) {
        rate_f_[3 * m + k] = (fk - last[k]) * per_substep;
        rate_t_[3 * m + k] = (tk - last[3 + k]) * per_substep;
      }
      if (linear_) {
        last[k] = fk;
        last[3 + k] = tk;
      }
    }
    // only the linear coupling reads them at the next step
    if (linear_) store_.held_step(i) = step;
  }
}

void NetSubsteps::gather_contacts(long long step)
{
  contact_m_.clear();
  contact_first_.clear();
  contact_f0_.clear();
  contact_x0_.clear();
  contact_r_.clear();
  const int nrecords = contacts_->count(step);
  if (nrecords == 0) return;
  // the records of each moving member together, in the members' order (a local member's
  // place in the net's copy is its place among the members, the moving ones first)
  std::vector<std::pair<int, int>> order;
  for (int r = 0; r < nrecords; ++r) {
    const int m = list_.net_place[contacts_->atom(r)];
    if (m >= 0 && m < list_.nmoving) order.push_back(std::make_pair(m, r));
  }
  std::sort(order.begin(), order.end());
  for (size_t c = 0; c < order.size(); ++c) {
    const int m = order[c].first;
    if (contact_m_.empty() || contact_m_.back() != m) {
      contact_m_.push_back(m);
      contact_first_.push_back(static_cast<int>(c));
      contact_f0_.insert(contact_f0_.end(), &held_f_[3 * m], &held_f_[3 * m] + 3);
      contact_x0_.insert(contact_x0_.end(), &list_.net_x[3 * m], &list_.net_x[3 * m] + 3);
    }
    contact_r_.push_back(order[c].second);
  }
  contact_first_.push_back(static_cast<int>(order.size()));
}

void NetSubsteps::contact_forces(double tau)
{
  for (size_t c = 0; c < contact_m_.size(); ++c) {
    const int m = contact_m_[c];
    const double *x = &list_.net_x[3 * m], *x0 = &contact_x0_[3 * c], *v = &list_.net_v[3 * m];
    const double dx[3] = {x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]};
    double *f = &held_f_[3 * m];
    for (int k = 0; k < 3; ++k) f[k] = contact_f0_[3 * c + k];
    for (int r = contact_first_[c]; r < contact_first_[c + 1]; ++r)
      add_contact_change(contacts_->record(contact_r_[r]), tau, dx, v, f);
  }
}

void NetSubsteps::second_half(int nsub)
{
  double **v = atom->v, **omega = atom->omega, **f = atom->f, **torque = atom->torque;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const double dtf = 0.5 * (update->dt / nsub) * force->ftm2v;
  const double dtfrotate = dtf / (list_.inertia() * kSphereInertia);  // keyword 'inertia'
  for (int m = 0; m < list_.nmoving; ++m) {
    const int i = list_.members[m];
    const double dtfm = dtf / rmass[i];
    for (int k = 0; k < 3; ++k) v[i][k] += dtfm * f[i][k];
    const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
    for (int k = 0; k < 3; ++k) omega[i][k] += dtirotate * torque[i][k];
  }
}

}  // namespace flexnet
