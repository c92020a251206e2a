/* ----------------------------------------------------------------------
   liggghts-flexnet: the rolling torque of Eq. (3) of the paper, as a pure
   function with no LIGGGHTS dependency, so that it can be unit tested.
------------------------------------------------------------------------- */

#ifndef FLEXNET_ROLLING_TORQUE_H
#define FLEXNET_ROLLING_TORQUE_H

#include <cmath>

namespace flexnet {

// Moment of inertia of a solid sphere, 2/5 m r^2, the value fix nve/sphere integrates with.
inline double sphere_inertia(double mass, double radius)
{
  return 0.4 * mass * radius * radius;
}

/* Rolling torque on ONE particle at ONE contact, Eq. (3) of the paper
   (Girolami et al. 2012; EDEM's "standard" constant directional torque):

     M_i = -mu_r * F_n * r_i * omega_i / |omega_i|

   omega   the particle's own angular velocity (rad/s)
   mu_r    rolling friction coefficient (-)
   fn      normal contact force (N); a tensile (negative) value gives no torque
   lever   distance from the particle's centre to the contact point (m)
   inertia the particle's moment of inertia (kg m^2)
   dt      time step (s); with stop_limit, together with inertia it caps the torque
   torque  result (N m), overwritten

   stop_limit: a constant torque applied for a whole step would reverse a slow spin
   (|omega| < dt |M| / I) and make the particle chatter about omega = 0. Velocity Verlet
   changes omega by dt*M/I between two force evaluations, so capping |M| at I |omega| / dt
   brings a particle with this one contact exactly to rest instead.
   Returns the magnitude of the torque applied. */
inline double eq3_rolling_torque(const double omega[3], double mu_r, double fn, double lever,
                                 double inertia, double dt, bool stop_limit, double torque[3])
{
  torque[0] = torque[1] = torque[2] = 0.0;
  const double wmag = std::sqrt(omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]);
  if (wmag <= 0.0 || fn <= 0.0 || mu_r <= 0.0) return 0.0;

  double mag = mu_r * fn * lever;
  // I |omega| / dt < mag, compared without the division, which most contacts do not need
  if (stop_limit && inertia * wmag < mag * dt) mag = inertia * wmag / dt;
  const double scale = -mag / wmag;
  torque[0] = scale * omega[0];
  torque[1] = scale * omega[1];
  torque[2] = scale * omega[2];
  return mag;
}

}  // namespace flexnet

#endif
