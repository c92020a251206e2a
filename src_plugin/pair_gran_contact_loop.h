/* ----------------------------------------------------------------------
   liggghts-flexnet: the package's own contact loop for pair_style gran
   with model hertz tangential history rolling_friction cdt/own (the
   combination every deck of the package uses), chosen by the pair style's
   keyword contact_loop flexnet (the default; own, its old name, is an alias)
   or stock.

   The same contacts, forces, torques and contact history as LIGGGHTS's
   loop (pair_gran_contact_loop_kernel.h, in the library's operations and
   order), without its per-contact passage through five sub-model objects.
   Everything else (settings, coefficients, history bookkeeping, restart)
   is the library's: the class is LIGGGHTS's Granular pair-style template
   for this combination with compute_force replaced. The style keeps the
   name "gran" because LIGGGHTS's fix contacthistory accepts no other.
   A step that needs what the own loop does not do (energy or virial
   tallies, compute pair/gran/local, stored contact forces, rigid bodies,
   multicontact, fix insert/stream/predefined) goes to the stock loop.
   For a fix bond/parallel with 'coupling contact' it also records the
   net's contacts with grains for the net's sub-steps
   (fix_bond_parallel_contacts.h).
   Doc page: src_plugin/doc/pair_gran_contact_loop.md
------------------------------------------------------------------------- */

#ifndef FLEXNET_PAIR_GRAN_CONTACT_LOOP_H
#define FLEXNET_PAIR_GRAN_CONTACT_LOOP_H

#include <cstdint>

namespace LAMMPS_NS {
class LAMMPS;
class PairGran;
}  // namespace LAMMPS_NS
namespace LIGGGHTS {
namespace PairStyles {
class IGranularPairStyle;
}
}  // namespace LIGGGHTS

namespace flexnet {
// The pair style for model hertz tangential history rolling_friction cdt/own (cohesion off,
// surface default), registered for that combination by flexnet_styles.cpp.
LIGGGHTS::PairStyles::IGranularPairStyle *create_pair_gran_contact_loop(LAMMPS_NS::LAMMPS *lmp,
                                                                        LAMMPS_NS::PairGran *parent, int64_t hash);
}  // namespace flexnet

#endif
