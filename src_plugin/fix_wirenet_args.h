/* ----------------------------------------------------------------------
   liggghts-flexnet: fix wirenet's arguments (doc/fix_wirenet.md) read into
   its settings, and the net's frame in the box, as pure functions with no
   LIGGGHTS dependency (tests/unit/).
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_WIRENET_ARGS_H
#define FLEXNET_FIX_WIRENET_ARGS_H

#include <string>
#include <vector>
#include "fix_wirenet_kernel.h"

namespace flexnet {

struct WirenetSettings {
  RhombicNetSpec spec;                // the mesh in its own plane (m, degrees)
  double origin[3];                   // the rectangle's bottom-left corner (m)
  double normal[3];                   // the plane's unit normal
  double up[3];                       // the direction that becomes the height (as given)
  double diameter, density;           // of the net's particles (m, kg/m^3)
  double gap;                         // basal gap (m)
  int type;                           // atom type of the net's particles
  int anchor_mask;                    // NetEdge bits of the held edges
  bool anchor_all;                    // every particle held (the rigid netting barrier)
  std::vector<std::string> warnings;  // legal input that is very likely a mistake

  WirenetSettings();
  // a particle with these edge bits is held by the supporting structure
  bool anchored(int edges) const { return anchor_all || (edges & anchor_mask) != 0; }
};

/* The arguments after `fix ID group wirenet`, checked (required keywords, signs, the mesh and
   the wire particles against each other, the frame), or ArgError (style_args.h) naming the
   keyword and the bad value; ntypes: the box's atom types, which 'type' must be one of. */
WirenetSettings parse_wirenet_args(const std::vector<std::string> &args, int ntypes);

/* The plane's frame: e_v is 'up' projected on the plane (unit), e_u = e_v x n, so that
   (e_u, e_v, n) is right-handed. Precondition: parse_wirenet_args accepted the settings. */
void wirenet_frame(const WirenetSettings &s, double eu[3], double ev[3]);

// The point (u, v) of the net's plane in the box: origin + u e_u + (gap + v) e_v.
void wirenet_point(const WirenetSettings &s, const double eu[3], const double ev[3], double u, double v, double x[3]);

}  // namespace flexnet

#endif
