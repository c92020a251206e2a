/* ----------------------------------------------------------------------
   liggghts-flexnet: the library's granular templates (pair and wall styles
   built from the stock sub-models), for the sources that instantiate them
   with the package's models: rolling_model_cdt_own.cpp and
   pair_gran_contact_loop.cpp.
------------------------------------------------------------------------- */

#ifndef FLEXNET_LIGGGHTS_GRANULAR_TEMPLATES_H
#define FLEXNET_LIGGGHTS_GRANULAR_TEMPLATES_H

// The library's headers are included as system headers, but GCC still reports
// -Wmaybe-uninitialized in their inline code once it is inlined into the templates instantiated
// with them (NormalModel<HOOKE>::dissipateElasticPotential's delta[3] through vectorScalarMult3D).
// Those warnings are the library's, not ours: they are silenced for these headers' lines only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// fix_insert_stream.h must precede pair_gran_base.h (which uses FixInsertStream).
#include "fix_insert_stream.h"
#include "contact_models.h"
// Included a second time, now without the *_MODEL macros, these pull in the stock sub-model
// classes that the templates are built from (as granular_styles.h does in the library).
#include "style_surface_model.h"
#include "style_normal_model.h"
#include "style_tangential_model.h"
#include "style_cohesion_model.h"
#include "style_rolling_model.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"
#pragma GCC diagnostic pop
#include "rolling_model_cdt_own.h"

#endif
