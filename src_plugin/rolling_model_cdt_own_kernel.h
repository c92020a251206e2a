/* ----------------------------------------------------------------------
   liggghts-flexnet: the rolling torque of Eq. (3) of the paper, as a pure
   function with no LIGGGHTS dependency, so that it can be unit tested.
------------------------------------------------------------------------- */

#ifndef FLEXNET_ROLLING_MODEL_CDT_OWN_KERNEL_H
#define FLEXNET_ROLLING_MODEL_CDT_OWN_KERNEL_H

#include <cmath>
#include "sphere.h"

namespace flexnet {

/* Rolling torque on ONE particle at ONE contact, Eq. (3) of the paper
   (Girolami et al. 2012; EDEM's "standard" constant directional torque):

     M_i = -mu_r * F_n * r_i * omega_i / |omega_i|

   What the particle's spin gives every one of its contacts is computed once per particle
   (spin_state) and then used at each contact (eq3_rolling_torque), which needs no square
   root, division or branch.

   omega   the particle's own angular velocity (rad/s)
   inertia the particle's moment of inertia (kg m^2)
   dt      time step (s); with stop_limit, together with inertia it caps the torque
   mu_r    rolling friction coefficient (-)
   fn      normal contact force (N); a tensile (negative) value gives no torque
   lever   distance from the particle's centre to the contact point (m)
   torque  result (N m), overwritten

   stop_limit: a constant torque applied for a whole step would reverse a slow spin
   (|omega| < dt |M| / I) and make the particle chatter about omega = 0. Velocity Verlet
   changes omega by dt*M/I between two force evaluations, so capping |M| at I |omega| / dt
   brings a particle with this one contact exactly to rest instead. */
struct SpinState {
  double against[3];  // -omega / |omega|, the torque's direction (zero without spin)
  double cap;         // the largest torque magnitude (N m): I |omega| / dt with stop_limit,
                      // else unbounded; zero without spin
};

// Written as selections, not branches, so that a loop over particles vectorises (spin_states).
inline SpinState spin_state(const double omega[3], double inertia, double dt, bool stop_limit)
{
  SpinState s;
  const double wmag = std::sqrt(omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]);
  const bool spinning = wmag > 0.0;
  const double inv = 1.0 / (spinning ? wmag : 1.0);
  for (int k = 0; k < 3; ++k) s.against[k] = spinning ? -omega[k] * inv : 0.0;
  const double cap = stop_limit ? inertia * wmag / dt : HUGE_VAL;
  s.cap = spinning ? cap : 0.0;
  return s;
}

/* spin_state of n particles at once: omega (rad/s, three values per particle), mass (kg) and
   radius (m) of each, solid spheres (sphere_inertia). */
void spin_states(int n, const double *omega, const double *mass, const double *radius, double dt, bool stop_limit,
                 SpinState *states);

// Returns the magnitude of the torque applied.
inline double eq3_rolling_torque(const SpinState &s, double mu_r, double fn, double lever, double torque[3])
{
  double mag = mu_r * fn * lever;
  mag = mag > 0.0 ? mag : 0.0;      // tension, or no coefficient: no torque
  mag = mag < s.cap ? mag : s.cap;  // the stop limit
  for (int k = 0; k < 3; ++k) torque[k] = mag * s.against[k];
  return mag;
}

// The same for one contact by itself.
inline double eq3_rolling_torque(const double omega[3], double mu_r, double fn, double lever, double inertia, double dt,
                                 bool stop_limit, double torque[3])
{
  return eq3_rolling_torque(spin_state(omega, inertia, dt, stop_limit), mu_r, fn, lever, torque);
}

}  // namespace flexnet

#endif
