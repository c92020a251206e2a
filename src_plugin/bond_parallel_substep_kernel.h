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

}  // namespace flexnet

#endif
