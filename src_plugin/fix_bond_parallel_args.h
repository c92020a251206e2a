/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's arguments (doc/fix_bond_parallel.md)
   read into its settings, and the bond coefficients that follow from them,
   as pure functions with no LIGGGHTS dependency (tests/unit/).
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_ARGS_H
#define FLEXNET_FIX_BOND_PARALLEL_ARGS_H

#include <string>
#include <vector>
#include "bond_parallel_kernel.h"

namespace flexnet {

// 'coupling': the other forces (contacts, walls, gravity) over the net's sub-steps
enum Coupling {
  kCouplingHeld,     // held at their value at the step's start (the default)
  kCouplingLinear,   // extrapolated in time from this step's and the last step's values
  kCouplingContact,  // the grains' contacts re-evaluated at each sub-step from their state at
                     // the step's start (NetContactRecords), the rest held
};

struct BondParallelSettings {
  bool modulus_mode;                  // stiffness from Young's and shear moduli (kn = E/L0, ks = G/L0)
  double kn_or_e, ks_or_g;            // Pa/m, or Pa in modulus mode
  double lambda;                      // bond radius multiplier (-)
  double zeta_n, zeta_t, zeta_r;      // damping ratios (-)
  double sigma_c, tau_c;              // strengths (Pa), 0 = unbreakable
  int maxbond;                        // bonds per atom that the arrays hold
  bool dt_error;                      // dt above the critical step: error (true) or warning
  std::string source_fix;             // 'from': the fix wirenet whose bonds are made
  std::string source_file;            // 'file': the file of atom ID pairs
  int substep_request;                // 0: no sub-stepping, -1: auto, n > 0: n sub-steps
  std::string substep_group;          // the atoms the fix integrates with sub-stepping
  double idle_v, idle_a;              // 'idle': the net at rest below these (m/s, m/s^2); 0: never idle
  double inertia;                     // 'inertia': the sub-stepped atoms' rotational inertia over a solid sphere's (-)
  Coupling coupling;                  // 'coupling': how the sub-steps see the other forces
  double wire_diameter;               // 'wire': the bond's diameter (m); 0: from 'radius'
  bool slack;                         // 'slack yes': no compression (a cable)
  std::string hinge_group;            // 'hinges': bonds touching this group's atoms are hinged
  double hinge_kept;                  // 'hinges': the fraction of their moment stiffness kept (0: a pin)
  bool axial_break;                   // 'breaks axial': sigma_max is F_n / A (else P&C 2004 Eq. 15)
  std::vector<std::string> warnings;  // legal input that is very likely a mistake

  BondParallelSettings();
  bool damped() const { return zeta_n > 0.0 || zeta_t > 0.0 || zeta_r > 0.0; }
  bool breakable() const { return sigma_c > 0.0 || tau_c > 0.0; }  // a strength is given
};

/* The arguments after `fix ID group bond/parallel`, or ArgError (style_args.h) naming the
   keyword and the bad value. */
BondParallelSettings parse_bond_parallel_args(const std::vector<std::string> &args);

/* The coefficients of one bond of reference length length0 between atoms of masses mi, mj
   (kg) and radii ri, rj (m): the stiffnesses per unit area (per length in modulus mode) and
   the damping coefficients c = 2 zeta sqrt(m k) of the two-body oscillators of each mode;
   hinged: one of its atoms is in the 'hinges' group (its moments keep hinge_kept). */
ParallelBondParams bond_params(const BondParallelSettings &s, double length0, double mi, double mj, double ri,
                               double rj, bool hinged = false);

}  // namespace flexnet

#endif
