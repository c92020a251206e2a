/* ----------------------------------------------------------------------
   liggghts-flexnet: registration of rolling model "cdt/own".

   LIGGGHTS's optimised granular styles are template instances, one per
   (normal, tangential, cohesion, rolling, surface) combination, looked up by
   GranStyle<...>::HASHCODE. The library only carries the stock combinations,
   so every combination that uses cdt/own is instantiated here; any other
   combination stops with LIGGGHTS's "Unknown rolling model".
------------------------------------------------------------------------- */

#include "liggghts_granular_templates.h"
#include "rolling_model_cdt_own.h"

using namespace LAMMPS_NS;
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

namespace {

template <typename Style>
PairStyles::IGranularPairStyle *create_pair(LAMMPS *lmp, PairGran *parent, int64_t hash)
{
  return new PairStyles::Granular<ContactModel<Style>>(lmp, parent, hash);
}

template <typename Style>
Walls::IGranularWall *create_wall(LAMMPS *lmp, FixWallGran *parent, int64_t hash)
{
  return new Walls::Granular<ContactModel<Style>>(lmp, parent, hash);
}

template <int NORMAL, int TANGENTIAL, int COHESION>
void add_combination(flexnet::GranPairCreator pair_creator =
                         &create_pair<GranStyle<NORMAL, TANGENTIAL, COHESION, ROLLING_CDT_OWN, SURFACE_DEFAULT>>)
{
  typedef GranStyle<NORMAL, TANGENTIAL, COHESION, ROLLING_CDT_OWN, SURFACE_DEFAULT> Style;
  PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE, pair_creator);
  Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &create_wall<Style>);
}

}  // namespace

void flexnet::register_rolling_model_cdt_own(GranPairCreator hertz_history)
{
  static bool done = false;  // the factories are process-wide singletons
  if (done) return;
  done = true;

  ContactModels::Factory::instance().addRollingModel(flexnet::kCdtOwnName, ROLLING_CDT_OWN);
  // The combinations the cases and calibration decks use, plus their Hooke twins; the decks'
  // own combination with the pair style handed in (the package's contact loop).
  add_combination<HERTZ, TANGENTIAL_HISTORY, COHESION_OFF>(hertz_history);
  add_combination<HOOKE, TANGENTIAL_HISTORY, COHESION_OFF>();
  add_combination<HERTZ, TANGENTIAL_NO_HISTORY, COHESION_OFF>();
}
