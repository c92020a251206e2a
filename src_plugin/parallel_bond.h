/* ----------------------------------------------------------------------
   liggghts-flexnet: the parallel bond of Potyondy & Cundall (2004), as pure
   functions with no LIGGGHTS dependency (unit tested in tests/unit/).

   A massless cylinder of radius R = lambda * min(r_i, r_j) glues particles
   i and j (Section 2.1 (b) of the paper). With the unit normal n from i to
   j, the bond carries a normal force, a shear force, a twisting moment about
   n and a bending moment normal to n:
     normal force    F_n = k_n A (L - L0)          (tension positive; total, not incremental,
                                                   so that it cannot drift)
     shear force     dF_s = k_s A du_s             P&C 2004, Eq. 12
     twisting moment dM_t = k_s J dtheta_n         P&C 2004, Eq. 13
     bending moment  dM_b = k_n I dtheta_s         P&C 2004, Eq. 13
   with A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2, k_n, k_s the stiffnesses
   per unit area (Pa/m; for a wire of Young's modulus E and shear modulus G,
   k_n = E / L0 and k_s = G / L0), du_s the increment of the relative
   tangential displacement of the bond's centre and dtheta the increment of
   relative rotation. The shear force and bending moment are rotated with
   the bond each step, so they stay normal to n (the bond's rotating frame).
   Maximum stresses at the bond's periphery (P&C 2004, Eq. 15):
     sigma_max = F_n / A + |M_b| R / I     tau_max = |F_s| / A + |M_t| R / J
------------------------------------------------------------------------- */

#ifndef FLEXNET_PARALLEL_BOND_H
#define FLEXNET_PARALLEL_BOND_H

#include <cmath>

namespace flexnet {

struct ParallelBondParams {
  double kn;         // normal stiffness per unit area (Pa/m)
  double ks;         // shear stiffness per unit area (Pa/m)
  double lambda;     // bond radius multiplier of min(r_i, r_j) (-)
  double sigma_c;    // tensile strength (Pa); <= 0: unbreakable in tension
  double tau_c;      // shear strength (Pa); <= 0: unbreakable in shear
  double damp_n;     // viscous damping of the relative normal velocity (N s/m)
  double damp_t;     // viscous damping of the relative tangential velocity (N s/m)
};

// What a bond remembers between steps (all in the global frame, kept normal to n where noted).
struct ParallelBondState {
  double length0;    // reference length L0 (m), the centre distance at bonding
  double fs[3];      // shear force on i (N), normal to n
  double mt;         // twisting moment on i about n (N m)
  double mb[3];      // bending moment on i (N m), normal to n
};

struct ParallelBondSection {
  double radius, area, inertia, polar;  // R, A, I, J
};

inline ParallelBondSection bond_section(double lambda, double ri, double rj)
{
  ParallelBondSection s;
  s.radius = lambda * (ri < rj ? ri : rj);
  const double r2 = s.radius * s.radius;
  s.area = M_PI * r2;
  s.inertia = 0.25 * M_PI * r2 * r2;
  s.polar = 0.5 * M_PI * r2 * r2;
  return s;
}

// Forces and torques of one bond on its two particles, plus its stresses.
struct ParallelBondResult {
  double fi[3];          // force on i (N); force on j is -fi
  double ti[3], tj[3];   // torques on i and j (N m)
  double fn;             // normal force (N), tension positive
  double sigma_max;      // maximum tensile stress (Pa)
  double tau_max;        // maximum shear stress (Pa)
};

inline double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Turns a vector that was normal to the old bond axis so that it is normal to the new axis n,
// keeping its length: the rotating frame of the bond.
inline void keep_normal_to(double vec[3], const double n[3])
{
  const double before = std::sqrt(dot3(vec, vec));
  if (before == 0.0) return;
  const double along = dot3(vec, n);
  for (int k = 0; k < 3; ++k) vec[k] -= along * n[k];
  const double after = std::sqrt(dot3(vec, vec));
  if (after > 0.0)
    for (int k = 0; k < 3; ++k) vec[k] *= before / after;
}

/* Advances one bond by one step of length dt and returns its action on i and j.
   dx = x_j - x_i (m), dv = v_j - v_i (m/s), wi, wj the angular velocities (rad/s),
   ri, rj the particle radii (m). */
inline ParallelBondResult parallel_bond_step(const ParallelBondParams &p, ParallelBondState &s,
                                             const double dx[3], const double dv[3],
                                             const double wi[3], const double wj[3],
                                             double ri, double rj, double dt)
{
  ParallelBondResult out;
  const ParallelBondSection sec = bond_section(p.lambda, ri, rj);
  const double length = std::sqrt(dot3(dx, dx));
  const double n[3] = {dx[0] / length, dx[1] / length, dx[2] / length};
  // The bond's centre splits the centre line in proportion to the radii.
  const double arm_i = length * ri / (ri + rj), arm_j = length - arm_i;

  keep_normal_to(s.fs, n);
  keep_normal_to(s.mb, n);

  // Velocity of j's surface point at the bond centre relative to i's (rigid-body motion).
  double wi_x_n[3], wj_x_n[3];
  cross3(wi, n, wi_x_n);
  cross3(wj, n, wj_x_n);
  double vrel[3];
  for (int k = 0; k < 3; ++k) vrel[k] = dv[k] - arm_j * wj_x_n[k] - arm_i * wi_x_n[k];
  const double vn = dot3(vrel, n);
  double vt[3];
  for (int k = 0; k < 3; ++k) vt[k] = vrel[k] - vn * n[k];

  // Eq. 12 (shear) and Eq. 13 (moments) of P&C 2004, increments on particle i.
  double dtheta[3];
  for (int k = 0; k < 3; ++k) dtheta[k] = (wj[k] - wi[k]) * dt;
  const double dtheta_n = dot3(dtheta, n);
  for (int k = 0; k < 3; ++k) {
    s.fs[k] += p.ks * sec.area * vt[k] * dt;
    s.mb[k] += p.kn * sec.inertia * (dtheta[k] - dtheta_n * n[k]);
  }
  s.mt += p.ks * sec.polar * dtheta_n;

  out.fn = p.kn * sec.area * (length - s.length0);
  double arm_force[3];
  for (int k = 0; k < 3; ++k) {
    // i is pulled towards j in tension and dragged along with j's relative motion
    out.fi[k] = (out.fn + p.damp_n * vn) * n[k] + s.fs[k] + p.damp_t * vt[k];
    arm_force[k] = s.fs[k] + p.damp_t * vt[k];
  }
  // The shear force acts at the bond centre: arm_i n x F on i, and (-arm_j n) x (-F) on j.
  double n_x_f[3];
  cross3(n, arm_force, n_x_f);
  for (int k = 0; k < 3; ++k) {
    const double moment = s.mt * n[k] + s.mb[k];
    out.ti[k] = arm_i * n_x_f[k] + moment;
    out.tj[k] = arm_j * n_x_f[k] - moment;
  }

  // Eq. 15 of P&C 2004 (tension positive here).
  const double mb_mag = std::sqrt(dot3(s.mb, s.mb));
  const double fs_mag = std::sqrt(dot3(s.fs, s.fs));
  out.sigma_max = out.fn / sec.area + mb_mag * sec.radius / sec.inertia;
  out.tau_max = fs_mag / sec.area + std::fabs(s.mt) * sec.radius / sec.polar;
  return out;
}

// The breakage test: a bond breaks for good when either maximum stress reaches its strength.
inline bool parallel_bond_breaks(const ParallelBondParams &p, const ParallelBondResult &r)
{
  return (p.sigma_c > 0.0 && r.sigma_max >= p.sigma_c) || (p.tau_c > 0.0 && r.tau_max >= p.tau_c);
}

/* Critical time step of the bond for the lighter particle (mass m, moment of inertia ip):
   sqrt(m / k) for the axial spring k = k_n A and sqrt(ip / k_rot) for the bending spring
   k_rot = k_n I, the smaller of the two. The run's time step should stay well below it. */
inline double parallel_bond_critical_dt(const ParallelBondParams &p, double ri, double rj,
                                        double m, double ip)
{
  const ParallelBondSection sec = bond_section(p.lambda, ri, rj);
  const double axial = std::sqrt(m / (p.kn * sec.area));
  const double bending = std::sqrt(ip / (p.kn * sec.inertia));
  return axial < bending ? axial : bending;
}

}  // namespace flexnet

#endif
