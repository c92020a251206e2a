/* ----------------------------------------------------------------------
   liggghts-flexnet: registration of rolling model "cdt/own".

   LIGGGHTS's optimised granular styles are template instances, one per
   (normal, tangential, cohesion, rolling, surface) combination, looked up by
   GranStyle<...>::HASHCODE. The library only carries the stock combinations,
   so every combination that uses cdt/own is instantiated here; any other
   combination stops with LIGGGHTS's "Unknown rolling model".
------------------------------------------------------------------------- */

// The library's headers are included as system headers, but GCC still reports
// -Wmaybe-uninitialized in their inline code once it is inlined into the templates instantiated
// below (NormalModel<HOOKE>::dissipateElasticPotential's delta[3] through vectorScalarMult3D).
// Those warnings are the library's, not ours: they are silenced for these headers' lines only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// fix_insert_stream.h must precede pair_gran_base.h (which uses FixInsertStream).
#include "fix_insert_stream.h"
#include "contact_models.h"
// Included a second time, now without the *_MODEL macros, these pull in the stock sub-model
// classes that the templates below are built from (as granular_styles.h does in the library).
#include "style_surface_model.h"
#include "style_normal_model.h"
#include "style_tangential_model.h"
#include "style_cohesion_model.h"
#include "style_rolling_model.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"
#pragma GCC diagnostic pop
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
void add_combination()
{
  typedef GranStyle<NORMAL, TANGENTIAL, COHESION, ROLLING_CDT_OWN, SURFACE_DEFAULT> Style;
  PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE, &create_pair<Style>);
  Walls::Factory::instance().addStyle("gran", Style::HASHCODE, &create_wall<Style>);
}

}  // namespace

void flexnet::register_rolling_model_cdt_own()
{
  static bool done = false;  // the factories are process-wide singletons
  if (done) return;
  done = true;

  ContactModels::Factory::instance().addRollingModel(flexnet::kCdtOwnName, ROLLING_CDT_OWN);
  // The combinations the cases and calibration decks use, plus their Hooke twins.
  add_combination<HERTZ, TANGENTIAL_HISTORY, COHESION_OFF>();
  add_combination<HOOKE, TANGENTIAL_HISTORY, COHESION_OFF>();
  add_combination<HERTZ, TANGENTIAL_NO_HISTORY, COHESION_OFF>();
}
