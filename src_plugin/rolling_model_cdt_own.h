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
#include "rolling_torque.h"

namespace LIGGGHTS {
namespace ContactModels {

// Identifier in LIGGGHTS's 6-bit rolling-model field; stock models use 1, 2, 3, 4, 6.
static const int ROLLING_CDT_OWN = 20;

template<>
class RollingModel<ROLLING_CDT_OWN> : public RollingModelBase {
public:
  RollingModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
    : RollingModelBase(lmp, hsetup, c), coeffRollFrict(NULL), stop_limit(true)
  {
  }

  void registerSettings(Settings &settings)
  {
    settings.registerOnOff("stopLimit", stop_limit, true);
  }

  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    registry.registerProperty("coeffRollFrict", &MODEL_PARAMS::createCoeffRollFrict);
    registry.connect("coeffRollFrict", coeffRollFrict, "rolling_model cdt/own");
    if (force->cg_active()) error->cg(FLERR, "rolling model cdt/own");
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    const double mu_r = coeffRollFrict[sidata.itype][sidata.jtype];
    // Elastic Hertz force k_n*delta_n: it is the force that holds the grains together. The
    // damping part changes sign with the normal velocity and would make the resisting torque
    // flip during rebound; at rest both readings are the same.
    const double fn = sidata.kn * sidata.deltan;
    const double dt = update->dt;
    double torque[3];

    // Lever arm: LIGGGHTS's own contact point (radius - delta_n/2), the arm of the tangential torque.
    flexnet::eq3_rolling_torque(atom->omega[sidata.i], mu_r, fn, sidata.cri,
                                flexnet::sphere_inertia(sidata.mi, sidata.radi), dt, stop_limit, torque);
    i_forces.delta_torque[0] += torque[0];
    i_forces.delta_torque[1] += torque[1];
    i_forces.delta_torque[2] += torque[2];

    if (sidata.is_wall) return;
    flexnet::eq3_rolling_torque(atom->omega[sidata.j], mu_r, fn, sidata.crj,
                                flexnet::sphere_inertia(sidata.mj, sidata.radj), dt, stop_limit, torque);
    j_forces.delta_torque[0] += torque[0];
    j_forces.delta_torque[1] += torque[1];
    j_forces.delta_torque[2] += torque[2];
  }

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}

private:
  double **coeffRollFrict;
  bool stop_limit;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace flexnet {
// Registers "cdt/own" with LIGGGHTS's contact-model factory and the pair and wall
// template instances of every model combination listed in rolling_model_cdt_own.cpp.
void register_rolling_model_cdt_own();
}

#endif
