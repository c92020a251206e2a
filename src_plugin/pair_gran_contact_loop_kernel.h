/* ----------------------------------------------------------------------
   liggghts-flexnet: the grain-grain contacts of the package's own contact
   loop for pair_style gran (contact_loop flexnet) as pure functions with no
   LIGGGHTS dependency: Hertz normal force with viscous damping, Mindlin
   tangential spring with history and Coulomb limit (the physics of
   LIGGGHTS's "model hertz tangential history" with its default surface
   model) and each particle's own rolling torque, Eq. (3) of the paper
   (rolling_model_cdt_own_kernel.h).

   The contacts go in batches, one array per quantity, so that the contact
   law runs over a batch in vector instructions (each branch of the law is
   computed and the taken one selected). Every value is the library's
   operations in the library's order, so the results are the library's to
   the last bit (tests/verification/test_contact_loop.py).
   Doc page: src_plugin/doc/pair_gran_contact_loop.md
------------------------------------------------------------------------- */

#ifndef FLEXNET_PAIR_GRAN_CONTACT_LOOP_KERNEL_H
#define FLEXNET_PAIR_GRAN_CONTACT_LOOP_KERNEL_H

#include "rolling_model_cdt_own_kernel.h"

namespace flexnet {

// The contact law's coefficients for one pair of atom types, as LIGGGHTS derives them from the
// materials (fix property/global): effective Young's and shear moduli, the damping factor
// beta = ln(e) / sqrt(ln(e)^2 + pi^2) of the restitution, sliding and rolling friction.
struct HertzCoefficients {
  double Yeff;     // Pa
  double Geff;     // Pa
  double betaeff;  // - (negative)
  double mu_s;     // -
  double mu_r;     // -
};

struct ContactSettings {
  double dt;                // time step (s)
  double nktv2p;            // LIGGGHTS's pressure-units factor (1 in SI)
  bool update_history;      // advance the tangential spring (computeflag and shearupdate)
  bool tangential_damping;  // "tangential_damping on" (LIGGGHTS's default)
  bool limit_force;         // "limitForce on": no attractive normal force
};

const int kContactBatch = 128;

/* A batch of n contacts between overlapping spheres i and j (rsq < (radi + radj)^2), one
   array per quantity. Inputs: del = x_i - x_j (m), rsq = |del|^2, radii (m), relative
   velocity v_i - v_j (m/s), angular velocities (rad/s), effective mass (kg), the pair's
   coefficients, both particles' spin states (SpinState), the tangential spring (m; advanced
   in place when the settings say so). Outputs: the force on i (N; j receives its opposite),
   the torques on i and j (N m: the tangential force's plus the rolling torque), and slip, 1
   where the tangential force is at its Coulomb limit, else 0. */
struct ContactBatch {
  int n;
  double dx[kContactBatch], dy[kContactBatch], dz[kContactBatch], rsq[kContactBatch];
  double radi[kContactBatch], radj[kContactBatch];
  double vrx[kContactBatch], vry[kContactBatch], vrz[kContactBatch];
  double wix[kContactBatch], wiy[kContactBatch], wiz[kContactBatch];
  double wjx[kContactBatch], wjy[kContactBatch], wjz[kContactBatch];
  double meff[kContactBatch];
  double Yeff[kContactBatch], Geff[kContactBatch], betaeff[kContactBatch], mu_s[kContactBatch], mu_r[kContactBatch];
  double aix[kContactBatch], aiy[kContactBatch], aiz[kContactBatch], capi[kContactBatch];  // spin state of i
  double ajx[kContactBatch], ajy[kContactBatch], ajz[kContactBatch], capj[kContactBatch];  // and of j
  double shx[kContactBatch], shy[kContactBatch], shz[kContactBatch];
  double fx[kContactBatch], fy[kContactBatch], fz[kContactBatch];
  double tix[kContactBatch], tiy[kContactBatch], tiz[kContactBatch];
  double tjx[kContactBatch], tjy[kContactBatch], tjz[kContactBatch];
  double slip[kContactBatch];
};

/* An atom's sphere, position and radius side by side: what the overlap test reads of each
   neighbour. LIGGGHTS keeps them in two arrays (x, radius), so a neighbour cost up to two cache
   misses; the neighbours of one atom are the overlap test's reads, most of which find no
   contact, so a sphere is 32 bytes (two per cache line) and a contact reads the rest of its
   atoms' values (velocity, mass, spin, type, mask) from LIGGGHTS's arrays. The values are
   copies, so the loop's arithmetic and its results are unchanged. */
struct alignas(32) Sphere {
  double x[3];
  double radius;
};

// The spheres of atoms 0..n-1 from LIGGGHTS's arrays (x: 3 per atom, radius: 1).
void pack_spheres(int n, const double *x, const double *radius, Sphere *out);

/* The overlap test over atom i's neighbours jlist[0..jnum-1] (atom indices in the bits
   neighmask keeps): writes to found the positions jj, in their order, of the neighbours within
   reach of i's sphere, rsq < reach_sq (radi + radj)^2 with rsq = |x_i - x_j|^2 summed as the
   contact law's caller does, and to found_rsq their rsq; returns their count. reach_sq is 1 for
   the spheres that overlap, the contact distance factor squared for those near enough for the
   models' surfacesClose (LIGGGHTS's test, pair_gran_base.h: rsq < reach_sq radsum radsum, the
   same bits). Without a branch per neighbour, since whether a neighbour touches is data the
   processor cannot predict. */
int neighbours_within(const Sphere &sphere_i, const Sphere *spheres, const int *jlist, int jnum, int neighmask,
                      double reach_sq, int *found, double *found_rsq);

/* The contact law over the batch:
   Hertz (Di Renzo & Di Maio 2004, as LIGGGHTS implements it): with R* = radi radj/(radi + radj)
   and the overlap delta_n, k_n = 4/3 Y* sqrt(R* delta_n), k_t = 8 G* sqrt(R* delta_n), damping
   -2 sqrt(5/6) beta sqrt(S m*) with S_n = 2 Y* sqrt(R* delta_n), S_t = k_t; the tangential
   spring advanced by the sliding velocity, kept in the tangent plane, and slipping back to
   mu_s |F_n| (Coulomb); the rolling torque -mu_r k_n delta_n r_c omega/|omega| of each
   particle, at its lever r_c = radius - delta_n/2 (Eq. (3) of the paper). */
void hertz_history_batch(ContactBatch &b, const ContactSettings &s);

/* What fix bond/parallel's 'coupling contact' needs to re-evaluate a contact of the law above
   within the step, for spheres at squared distance rsq: the overlap delta_n (m); the Hertz
   factor c of the elastic normal force c delta_n^(3/2) = k_n delta_n (N/m^1.5, 4/3 Y* sqrt(R*));
   the normal damping coefficient cn (N s/m); the tangential stiffness kt = 8 G* sqrt(R*
   delta_n) (N/m, Mindlin's spring) and damping ct (N s/m), both zero while the contact slips
   (its tangential force then stays at mu_s F_n), ct zero without tangential damping. */
struct ContactState {
  double deltan, hertz, cn, kt, ct;
};
ContactState hertz_contact_state(double rsq, double radi, double radj, const HertzCoefficients &c, double meff,
                                 double nktv2p, bool slipping, bool tangential_damping);

}  // namespace flexnet

#endif
