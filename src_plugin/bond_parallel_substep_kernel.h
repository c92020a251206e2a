/* ----------------------------------------------------------------------
   liggghts-flexnet: loops over the net's atoms that fix bond/parallel runs
   every step or sub-step, as pure functions with no LIGGGHTS dependency
   (unit tested in tests/unit/). Each is written over arrays with no
   dependence from one value to the next, so that the compiler turns it into
   vector instructions; every value is computed by the same operations in the
   same order as one atom at a time, so the results are the same bits.
------------------------------------------------------------------------- */

#ifndef FLEXNET_BOND_PARALLEL_SUBSTEP_KERNEL_H
#define FLEXNET_BOND_PARALLEL_SUBSTEP_KERNEL_H

namespace flexnet {

/* r-RESPA for the bonded forces (Tuckerman, Berne & Martyna 1992, with the slow force spread
   over the inner steps): at the start of sub-step s (s = 1 ... n_sub - 1), each atom takes the
   closing half kick of the last sub-step and the opening half kick of this one, both with the
   other forces of that instant, F_h + s dF_h (their value at the step's start and their change
   per sub-step), plus the bonds' forces F_b of the last sub-step, then drifts:
     v += (h / m) (F_h + s dF_h + F_b)     omega += (h / I) (T_h + s dT_h + T_b)     x += h v
   n values, three per atom (x, y, z): kick_v = h / m and kick_w = h / I of each value's atom,
   held_f / held_t the other forces (N) and torques (N m) at the step's start, rate_f / rate_t
   their change per sub-step (zero: held), bond_f / bond_t the bonds' (N, N m); x (m), v (m/s)
   and omega (rad/s) advance in place. */
void substep_kick_drift(int n, double h, const double *kick_v, const double *kick_w, const double *held_f,
                        const double *held_t, const double *rate_f, const double *rate_t, int s, const double *bond_f,
                        const double *bond_t, double *x, double *v, double *omega);

/* 'coupling contact': a sub-stepped atom's contact with an atom the sub-steps do not move (a
   grain), recorded when the contacts are evaluated, so that the sub-steps follow the atom's own
   motion against it at h instead of at the step (a light net particle pressed by a heavy grain
   oscillates faster than the step resolves, and an impact's force grows within the step). A
   record holds kContactValues values: the unit normal e from the grain to the atom; the overlap
   delta0 (m) then; the Hertz factor c of the elastic normal force c delta^(3/2) (N/m^1.5); the
   normal damping cn (N s/m); the tangential stiffness kt (N/m) and damping ct (N s/m), zero
   while the contact slips; the grain's velocity over the step (m/s); the atom's velocity then
   (m/s); and the contact's force on the atom then (N). */
const int kContactValues = 17;

// the record of one contact (the values above, in that order)
void make_contact_record(double *record, const double e[3], double delta0, double hertz, double cn, double kt,
                         double ct, const double v_grain[3], const double v_atom[3], const double f0[3]);

/* Adds to out (N) the change of the contact's force on the atom a time tau (s) after it was
   evaluated, the atom displaced by dx (m) and moving at v (m/s), the grain moved on at its
   velocity: with the relative displacement u = dx - tau v_grain, the overlap delta = delta0 -
   e.u, the normal force c delta^(3/2) (Hertz, exact in the overlap) less c delta0^(3/2), less
   cn e.(v - v0); the tangential spring -kt (I - e e^T) u, less ct (I - e e^T) (v - v0). Once the
   overlap is gone the contact's whole force is: the change is -f0. */
void add_contact_change(const double *record, double tau, const double dx[3], const double v[3], double out[3]);

}  // namespace flexnet

#endif
