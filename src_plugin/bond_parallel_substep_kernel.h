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

/* r-RESPA for the bonded forces (Tuckerman, Berne & Martyna 1992, with the slow force held
   over the inner steps): between two sub-steps of length h, each atom takes the closing half
   kick of the last sub-step and the opening half kick of this one, both with the held other
   forces F_h plus the bonds' forces F_b of the last sub-step, then drifts:
     v += (h / m) (F_h + F_b)     omega += (h / I) (T_h + T_b)     x += h v
   n values, three per atom (x, y, z): kick_v = h / m and kick_w = h / I of each value's atom,
   held_f / held_t the held forces (N) and torques (N m), bond_f / bond_t the bonds' (N, N m);
   x (m), v (m/s) and omega (rad/s) advance in place. */
void substep_kick_drift(int n, double h, const double *kick_v, const double *kick_w, const double *held_f,
                        const double *held_t, const double *bond_f, const double *bond_t, double *x, double *v,
                        double *omega);

}  // namespace flexnet

#endif
