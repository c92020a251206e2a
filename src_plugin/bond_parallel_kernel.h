/* ----------------------------------------------------------------------
   liggghts-flexnet: the parallel bond of Potyondy & Cundall (2004), as pure
   functions with no LIGGGHTS dependency (unit tested in tests/unit/).

   A massless cylinder of radius R = lambda * min(r_i, r_j) (or a wire's
   radius, given) glues particles i and j (Section 2.1 (b) of the paper). With the unit normal n from i to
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
   or, for a ductile wire that yields in bending and breaks in tension, sigma_max = F_n / A.
   Optional viscous damping acts on the relative velocity at the bond centre
   (normal and tangential parts) and on the relative angular velocity.
   Two options make the bond a wire rather than a bar:
     a hinge keeps only the fraction 1 - h of k_n I and k_s J (h = 1: a
       spherical pin at the bond centre, which passes forces but no moment:
       the crossing of a wire mesh, whose wires turn about each other);
     a slack bond carries no compression (F_n = 0 and no normal damping for
       L < L0): a thin wire buckles at a negligible load, as a cable does.
------------------------------------------------------------------------- */

#ifndef FLEXNET_BOND_PARALLEL_KERNEL_H
#define FLEXNET_BOND_PARALLEL_KERNEL_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include "vec3.h"

namespace flexnet {

struct ParallelBondParams {
  double kn;       // normal stiffness per unit area (Pa/m)
  double ks;       // shear stiffness per unit area (Pa/m)
  double lambda;   // bond radius multiplier of min(r_i, r_j) (-)
  double sigma_c;  // tensile strength (Pa); <= 0: unbreakable in tension
  double tau_c;    // shear strength (Pa); <= 0: unbreakable in shear
  double damp_n;   // viscous damping of the relative normal velocity (N s/m)
  double damp_t;   // viscous damping of the relative tangential velocity (N s/m)
  double damp_r;   // viscous damping of the relative angular velocity (N m s)
  // The wire options; zero in every one is the plain parallel bond of P&C 2004.
  double wire_radius;  // > 0: the bond's radius R (m), instead of lambda min(r_i, r_j)
  double hinge;        // the fraction of the bending and twisting stiffness removed (0: welded, 1: a pin)
  double slack;        // 1: no compression (a cable), 0: tension and compression alike
  double axial_break;  // 1: sigma_max is F_n / A (a ductile wire yields in bending), 0: Eq. 15's
};

// What a bond remembers between steps (all in the global frame, kept normal to n where noted).
struct ParallelBondState {
  double length0;  // reference length L0 (m), the centre distance at bonding
  double fs[3];    // shear force on i (N), normal to n
  double mt;       // twisting moment on i about n (N m)
  double mb[3];    // bending moment on i (N m), normal to n
  double n[3];     // the bond's axis in the last step (zero before the first)
};

/* The state as the plain doubles that restart files and atom migration carry, in the fields'
   order above (the struct is that list: nothing else may be added to it). */
const int kBondStateValues = 11;
static_assert(sizeof(ParallelBondState) == kBondStateValues * sizeof(double),
              "ParallelBondState must hold kBondStateValues doubles and nothing else");
inline void bond_state_to_values(const ParallelBondState &s, double *values)
{
  std::memcpy(values, &s, sizeof(s));
}
inline void bond_state_from_values(const double *values, ParallelBondState &s)
{
  std::memcpy(&s, values, sizeof(s));
}

struct ParallelBondSection {
  double radius, area, inertia, polar;  // R, A, I, J
};

inline ParallelBondSection bond_section(double lambda, double ri, double rj, double wire_radius = 0.0)
{
  ParallelBondSection s;
  s.radius = wire_radius > 0.0 ? wire_radius : lambda * (ri < rj ? ri : rj);
  const double r2 = s.radius * s.radius;
  s.area = M_PI * r2;
  s.inertia = 0.25 * M_PI * r2 * r2;
  s.polar = 0.5 * M_PI * r2 * r2;
  return s;
}

// Forces and torques of one bond on its two particles, plus its stresses.
struct ParallelBondResult {
  double fi[3];         // force on i (N); force on j is -fi
  double ti[3], tj[3];  // torques on i and j (N m)
  double fn;            // elastic normal force (N), tension positive
  double sigma_max;     // maximum tensile stress (Pa)
  double tau_max;       // maximum shear stress (Pa)
};

// Elastic normal force and the peripheral stresses of Eq. 15 (P&C 2004) for a bond of the
// current length; also what the outputs report between steps.
inline ParallelBondSection bond_section(const ParallelBondParams &p, double ri, double rj)
{
  return bond_section(p.lambda, ri, rj, p.wire_radius);
}

// The elastic normal force of a bond stretched by `stretch` = L - L0 (m): a slack bond's is 0
// in compression.
inline double bond_normal_force(double kn_area, double stretch, double slack)
{
  return kn_area * stretch * (stretch < 0.0 ? 1.0 - slack : 1.0);
}

inline void parallel_bond_stresses(const ParallelBondParams &p, const ParallelBondState &s,
                                   const ParallelBondSection &sec, double length, double &fn, double &sigma_max,
                                   double &tau_max)
{
  fn = bond_normal_force(p.kn * sec.area, length - s.length0, p.slack);
  sigma_max = fn / sec.area + (1.0 - p.axial_break) * (std::sqrt(dot3(s.mb, s.mb)) * sec.radius / sec.inertia);
  tau_max = std::sqrt(dot3(s.fs, s.fs)) / sec.area + std::fabs(s.mt) * sec.radius / sec.polar;
}

/* A batch of bonds in columns (a structure of arrays), so that one loop advances many bonds
   with the processor's vector instructions: value c of bond e is data[c * stride + e], for
   stride >= the number of bonds. Vectors take three consecutive columns (x, y, z). A batch has
   two parts: what its bonds keep from step to step (bond_column), and a step's inputs and
   results (work_column), needed only while that step handles the batch, so that a caller can
   reuse one small work area (cache-resident) for many batches. */
namespace bond_column {
enum {
  // the reference length L0 (m, part of the state), then the bond's constants
  // (bond_batch_set_constants): k_n A, k_s A (N/m), k_n I, k_s J (N m), the share of the
  // centre line on i's side r_i / (r_i + r_j), the damping (N s/m, N s/m, N m s) and the
  // section R (m), A (m^2), I, J (m^4), 1 for a slack bond (no compression), else 0, and the
  // share of the bending stress in sigma_max (1: Eq. 15 of P&C 2004, 0: axial stress only)
  LENGTH0 = 0,
  KN_A,
  KS_A,
  KN_I,
  KS_J,
  SHARE_I,
  DAMP_N,
  DAMP_T,
  DAMP_R,
  RADIUS,
  AREA,
  INERTIA,
  POLAR,
  SLACK,
  BENDING_STRESS,
  // the state: ParallelBondState's values (bond_state_to_values) from FS on, L0 apart
  FS = 15,
  MT = 18,
  MB = 19,
  AXIS = 22,
  COUNT = 25
};
// the batch's column of the state's value v (0 <= v < kBondStateValues), and back (in bytes)
inline int state_column(int v)
{
  return v == 0 ? LENGTH0 : FS + v - 1;
}
constexpr size_t state_value_offset(int column)
{
  return (column - FS + 1) * sizeof(double);
}
static_assert(COUNT == FS + kBondStateValues - 1, "the state's values end the bond columns");
static_assert(offsetof(ParallelBondState, fs) == state_value_offset(FS) &&
                  offsetof(ParallelBondState, mt) == state_value_offset(MT) &&
                  offsetof(ParallelBondState, mb) == state_value_offset(MB) &&
                  offsetof(ParallelBondState, n) == state_value_offset(AXIS),
              "the state's columns follow ParallelBondState's fields");
}  // namespace bond_column
namespace work_column {
enum {
  // the step's inputs: dx = x_j - x_i (m), dv = v_j - v_i (m/s), the two angular velocities (rad/s)
  DX = 0,
  DV = 3,
  WI = 6,
  WJ = 9,
  // the results: force on i (j feels -FI), torques on i and j, length (m), elastic normal force
  // (N, tension positive) and, when asked for, the stresses of P&C 2004, Eq. 15 (Pa)
  FI = 12,
  TI = 15,
  TJ = 18,
  LENGTH = 21,
  FN,
  SIGMA,
  TAU,
  COUNT
};
}

// The stride that parallel_bond_batch is fastest with: blocks of this many bonds.
const int kBondBlock = 64;

void bond_batch_set_constants(double *bonds, int stride, int e, const ParallelBondParams &p, double ri, double rj);
void bond_batch_set_state(double *bonds, int stride, int e, const ParallelBondState &s);
void bond_batch_get_state(const double *bonds, int stride, int e, ParallelBondState &s);

/* Advances the n bonds of a batch (bonds: bond_column, work: work_column, both with the same
   stride, not overlapping) by one step of length dt and writes their action on i and j (the
   results columns of work). dt = 0 evaluates the forces without advancing the state (a run's
   setup, where no step has been taken). The stresses cost two square roots and four
   divisions per bond, so they are computed only when asked for (with_stresses), else left
   alone. Any stride works; kBondBlock is the fastest (a loop compiled for it). */
void parallel_bond_batch(int n, int stride, double *bonds, double *work, double dt, bool with_stresses);

/* One bond by itself (a batch of one): dx = x_j - x_i (m), dv = v_j - v_i (m/s), wi, wj the
   angular velocities (rad/s), ri, rj the particle radii (m). Without with_stresses,
   sigma_max and tau_max are returned as 0. */
ParallelBondResult parallel_bond_step(const ParallelBondParams &p, ParallelBondState &s, const double dx[3],
                                      const double dv[3], const double wi[3], const double wj[3], double ri, double rj,
                                      double dt, bool with_stresses = true);

// The breakage test: a bond breaks for good when either maximum stress reaches its strength.
inline bool parallel_bond_breaks(double sigma_c, double tau_c, double sigma_max, double tau_max)
{
  return (sigma_c > 0.0 && sigma_max >= sigma_c) || (tau_c > 0.0 && tau_max >= tau_c);
}

inline bool parallel_bond_breaks(const ParallelBondParams &p, const ParallelBondResult &r)
{
  return parallel_bond_breaks(p.sigma_c, p.tau_c, r.sigma_max, r.tau_max);
}

/* A bond's coefficients mode by mode: translation along the bond and across it, rotation by
   bending and by twisting. For stiffness: k_n A, k_s A, k_n I, k_s J; for damping: c_n, c_t,
   c_r, c_r. (The shear force's lever arms to the bond centre enter the linearised bond,
   parallel_bond_linear_action, through bond_arm_i.) */
struct ParallelBondModes {
  double axial, shear, bending, twisting;
};

// The arm from particle i's centre to the bond centre, which divides the centre line of
// length length0 in proportion to the radii (j's arm is length0 minus it).
inline double bond_arm_i(double length0, double ri, double rj)
{
  return length0 * ri / (ri + rj);
}

/* The stiffness of each mode, as in tension (a slack bond's axial stiffness at L < L0 is 0;
   the critical step takes the stiffer branch). A hinge keeps 1 - h of the moments' stiffness. */
inline ParallelBondModes parallel_bond_stiffness(const ParallelBondParams &p, double ri, double rj)
{
  const ParallelBondSection sec = bond_section(p, ri, rj);
  const double moments = 1.0 - p.hinge;
  ParallelBondModes k = {p.kn * sec.area, p.ks * sec.area, moments * p.kn * sec.inertia, moments * p.ks * sec.polar};
  return k;
}

inline ParallelBondModes parallel_bond_damping(const ParallelBondParams &p)
{
  ParallelBondModes c = {p.damp_n, p.damp_t, p.damp_r, p.damp_r};
  return c;
}

/* The elastic energy a bond stores (J): its normal force, shear force and moments over their
   springs, 1/2 (F_n^2 / (k_n A) + |F_s|^2 / (k_s A) + M_t^2 / (k_s J) + |M_b|^2 / (k_n I)); fn
   is its elastic normal force (parallel_bond_stresses: 0 for a slack bond in compression), a
   mode whose stiffness is 0 (a pin's moments) stores nothing. */
inline double parallel_bond_energy(const ParallelBondParams &p, const ParallelBondState &s, double ri, double rj,
                                   double fn)
{
  const ParallelBondModes k = parallel_bond_stiffness(p, ri, rj);
  const double terms[4] = {fn * fn, dot3(s.fs, s.fs), s.mt * s.mt, dot3(s.mb, s.mb)};
  const double springs[4] = {k.axial, k.shear, k.twisting, k.bending};
  double energy = 0.0;
  for (int m = 0; m < 4; ++m)
    if (springs[m] > 0.0) energy += 0.5 * terms[m] / springs[m];
  return energy;
}

/* Critical time step of one damped oscillator of inertia m, stiffness k and damping c under
   velocity Verlet: dt_c = (2 / omega) (sqrt(1 + zeta^2) - zeta), omega = sqrt(k / m),
   zeta = c / (2 m omega). */
inline double damped_critical_dt(double m, double k, double c)
{
  if (!(k > 0.0)) return c > 0.0 ? 2.0 * m / c : HUGE_VAL;
  const double omega = std::sqrt(k / m), zeta = c / (2.0 * m * omega);
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

/* The linearised bond (about its current direction n, P&C 2004, Eqs. 12-13 for small
   increments) applied to small displacements and rotations of its two particles,
   in = (u_i, theta_i, u_j, theta_j): out = K_b in, the generalised forces (forces and moments
   on i, then on j) that hold them there. With d = u_j - u_i + n x (a_i theta_i + a_j theta_j)
   the displacement of j's side of the bond centre relative to i's (a_i, a_j the arms from the
   particles to the centre) and t = theta_j - theta_i the relative rotation, the bond carries
   f = k.axial (d.n) n + k.shear (d - (d.n) n) and m = k.twisting (t.n) n + k.bending
   (t - (t.n) n); out is (-f, -a_i n x f - m, f, -a_j n x f + m). The same with the damping
   modes (parallel_bond_damping) gives the damping matrix's action on velocities. A rigid
   motion gives 0, and K_b is symmetric (tests/unit). */
void parallel_bond_linear_action(const ParallelBondModes &k, const double n[3], double arm_i, double arm_j,
                                 const double in[12], double out[12]);

/* Sub-steps per time step for the net's own integration (fix bond/parallel substep auto): the
   fewest n >= 1 with dt / n <= fraction * dt_critical. */
inline int substep_count(double dt, double dt_critical, double fraction)
{
  const double limit = fraction * dt_critical;
  if (!(dt > limit)) return 1;
  int n = static_cast<int>(std::ceil(dt / limit));
  while (dt / n > limit) ++n;  // ceil of a rounded quotient can fall one short
  return n;
}

}  // namespace flexnet

#endif
