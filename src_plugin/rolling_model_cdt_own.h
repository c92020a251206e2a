/* ----------------------------------------------------------------------
   liggghts-flexnet: rolling model "cdt/own" for pair_style gran and
   fix wall/gran: the constant directional torque of Eq. (3) of the paper,
   driven by each particle's OWN angular velocity and lever arm.

   Stock "cdt" uses the relative angular velocity omega_i - omega_j and the
   reduced radius for both particles, so two grains spinning together feel no
   torque there; here each feels -mu_r F_n r_i omega_i/|omega_i|.
   Doc page: src_plugin/doc/rolling_model_cdt_own.md
------------------------------------------------------------------------- */

#ifndef FLEXNET_ROLLING_MODEL_CDT_OWN_H
#define FLEXNET_ROLLING_MODEL_CDT_OWN_H

#include "contact_models.h"
#include "rolling_model_base.h"
#include "atom.h"
#include "error.h"
#include "force.h"
#include "update.h"
#include "rolling_model_cdt_own_kernel.h"
#include "style_io.h"
#include <string>
#include <vector>

namespace LIGGGHTS {
namespace ContactModels {

// Identifier in LIGGGHTS's 6-bit rolling-model field; stock models use 1, 2, 3, 4, 6.
static const int ROLLING_CDT_OWN = 20;

template <>
class RollingModel<ROLLING_CDT_OWN> : public RollingModelBase {
public:
  RollingModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
      : RollingModelBase(lmp, hsetup, c), coeffRollFrict(NULL), stop_limit(true), in_pass(false), warned(false)
  {
  }

  void registerSettings(Settings &settings) { settings.registerOnOff("stopLimit", stop_limit, true); }

  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    registry.registerProperty("coeffRollFrict", &MODEL_PARAMS::createCoeffRollFrict);
    registry.connect("coeffRollFrict", coeffRollFrict, "rolling_model cdt/own");
    if (force->cg_active()) error->cg(FLERR, "rolling model cdt/own");
    check_coefficients();
  }

  /* A pair style's pass over its contacts (begun and ended by these two; a wall's contacts
     have no pass): each particle's spin state once, for all its contacts, since no spin
     changes during the pass. */
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &)
  {
    // LIGGGHTS's per-atom vectors are contiguous (memory->create), so omega is indexed from its first row
    const int nall = atom->nlocal + atom->nghost;
    spins.resize(nall);
    if (nall) flexnet::spin_states(nall, atom->omega[0], atom->rmass, atom->radius, update->dt, stop_limit, &spins[0]);
    in_pass = true;
  }

  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) { in_pass = false; }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    const double mu_r = coeffRollFrict[sidata.itype][sidata.jtype];
    // Elastic Hertz force k_n*delta_n: it is the force that holds the grains together. The
    // damping part changes sign with the normal velocity and would make the resisting torque
    // flip during rebound; at rest both readings are the same.
    const double fn = sidata.kn * sidata.deltan;
    double torque[3];

    // Lever arm: LIGGGHTS's own contact point (radius - delta_n/2), the arm of the tangential torque.
    torque_on(sidata.i, sidata.mi, sidata.radi, mu_r, fn, sidata.cri, torque);
    i_forces.delta_torque[0] += torque[0];
    i_forces.delta_torque[1] += torque[1];
    i_forces.delta_torque[2] += torque[2];

    if (sidata.is_wall) return;
    torque_on(sidata.j, sidata.mj, sidata.radj, mu_r, fn, sidata.crj, torque);
    j_forces.delta_torque[0] += torque[0];
    j_forces.delta_torque[1] += torque[1];
    j_forces.delta_torque[2] += torque[2];
  }

  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}

private:
  // LIGGGHTS reads coefficientRollingFriction without a range: a negative one would drive the
  // spin (an error), one above 1 is a torque above F_n r, no rolling friction (a warning).
  void check_coefficients()
  {
    const int ntypes = atom->ntypes;
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j) {
        const double mu_r = coeffRollFrict[i][j];
        if (mu_r >= 0.0 && mu_r <= 1.0) continue;
        const std::string msg = "rolling_friction cdt/own: coefficientRollingFriction " + flexnet::fmt(mu_r) +
                                " for atom types " + std::to_string(i) + " and " + std::to_string(j);
        if (!(mu_r >= 0.0)) error->all(FLERR, (msg + " must be >= 0").c_str());
        if (!warned) flexnet::warn(lmp, msg + " is above 1 (a torque larger than F_n r)");
        warned = true;
      }
  }

  // atom i's torque at one contact: from its spin state of the pass, or (a wall) computed here
  void torque_on(int i, double mass, double radius, double mu_r, double fn, double lever, double torque[3]) const
  {
    if (in_pass)
      flexnet::eq3_rolling_torque(spins[i], mu_r, fn, lever, torque);
    else
      flexnet::eq3_rolling_torque(atom->omega[i], mu_r, fn, lever, flexnet::sphere_inertia(mass, radius), update->dt,
                                  stop_limit, torque);
  }

  double **coeffRollFrict;
  bool stop_limit;
  std::vector<flexnet::SpinState> spins;  // of every local and ghost atom, during a pass
  bool in_pass;
  bool warned;  // the above-1 warning once per model
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace flexnet {
// The model's name in pair_style gran and fix wall/gran commands.
const char *const kCdtOwnName = "cdt/own";
// What makes the pair style of a model combination (the type of LIGGGHTS's pair-style factory).
typedef LIGGGHTS::PairStyles::IGranularPairStyle *(*GranPairCreator)(LAMMPS_NS::LAMMPS *, LAMMPS_NS::PairGran *,
                                                                     int64_t);
// Registers "cdt/own" with LIGGGHTS's contact-model factory and the pair and wall
// template instances of every model combination listed in rolling_model_cdt_own.cpp; the
// pair style of hertz tangential history cdt/own is hertz_history's (the package's contact
// loop, which flexnet_styles.cpp hands in), the others LIGGGHTS's template.
void register_rolling_model_cdt_own(GranPairCreator hertz_history);
}  // namespace flexnet

#endif
