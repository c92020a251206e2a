/* ----------------------------------------------------------------------
   liggghts-flexnet: fix wirenet's arguments (see fix_wirenet_args.h).
------------------------------------------------------------------------- */

#include "fix_wirenet_args.h"

#include "style_args.h"
#include "vec3.h"

namespace flexnet {

namespace {

// Below 100 or above 30000 kg/m^3 is no solid's density: g/cm^3 or a typing error.
const double kMinDensity = 100.0, kMaxDensity = 30000.0;

double norm2(const double w[3])
{
  return w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
}

// 'anchor none | all | one or more of left right bottom top': the words it takes
void read_anchor(ArgReader &in, WirenetSettings &s)
{
  s.anchor_mask = 0;
  s.anchor_all = false;
  int words = 0;
  while (!in.done()) {
    const std::string edge = *in.peek();
    int bit = 0;
    if (edge == "left")
      bit = EDGE_LEFT;
    else if (edge == "right")
      bit = EDGE_RIGHT;
    else if (edge == "bottom")
      bit = EDGE_BOTTOM;
    else if (edge == "top")
      bit = EDGE_TOP;
    else if ((edge == "all" || edge == "none") && words == 0) {
      in.word();
      s.anchor_all = edge == "all";
      return;
    } else
      break;
    in.word();
    s.anchor_mask |= bit;
    ++words;
  }
  if (words == 0) in.fail("'anchor' expects none, all, or edges among left right bottom top");
}

}  // namespace

WirenetSettings::WirenetSettings() : diameter(-1.0), density(-1.0), gap(0.0), type(0), anchor_mask(0), anchor_all(false)
{
  spec.width = spec.height = spec.mesh = spec.spacing = -1.0;
  spec.alpha_deg = 45.0;
  for (int k = 0; k < 3; ++k) origin[k] = normal[k] = up[k] = 0.0;
  normal[0] = 1.0;
  up[2] = 1.0;
}

WirenetSettings parse_wirenet_args(const std::vector<std::string> &args, int ntypes)
{
  WirenetSettings s;
  ArgReader in("wirenet", args);
  bool have_origin = false, have_normal = false, have_type = false;
  while (!in.done()) {
    const std::string key = in.word();
    if (key == "type") {
      s.type = in.integer("type", 1);
      have_type = true;
    } else if (key == "width")
      s.spec.width = in.number("width");
    else if (key == "height")
      s.spec.height = in.number("height");
    else if (key == "mesh")
      s.spec.mesh = in.number("mesh");
    else if (key == "spacing")
      s.spec.spacing = in.number("spacing");
    else if (key == "angle")
      s.spec.alpha_deg = in.number("angle");
    else if (key == "diameter")
      s.diameter = in.number("diameter");
    else if (key == "density")
      s.density = in.number("density");
    else if (key == "gap")
      s.gap = in.number("gap");
    else if (key == "anchor")
      read_anchor(in, s);
    else if (key == "origin" || key == "normal" || key == "up") {
      double *target = key == "origin" ? s.origin : (key == "normal" ? s.normal : s.up);
      for (int k = 0; k < 3; ++k) target[k] = in.number(key);
      have_origin = have_origin || key == "origin";
      have_normal = have_normal || key == "normal";
    } else
      in.fail("unknown keyword '" + key + "'");
  }

  if (!have_type) in.fail("'type' is required (the atom type of the net's particles)");
  if (s.type > ntypes)
    in.fail("'type' must be an existing atom type (1-" + std::to_string(ntypes) + "), got " + std::to_string(s.type));
  if (!have_origin || !have_normal) in.fail("'origin' and 'normal' are required");
  if (!(s.diameter > 0.0)) in.fail("'diameter' must be given and > 0");
  if (!(s.density > 0.0)) in.fail("'density' must be given and > 0");
  if (!(s.gap >= 0.0)) in.fail("'gap' must be >= 0");
  const std::string problem = check_rhombic_net(s.spec);
  if (!problem.empty()) in.fail(problem);
  std::string warning;
  const std::string size_problem = check_wire_particles(s.spec, s.diameter, warning);
  if (!size_problem.empty()) in.fail(size_problem);
  if (!warning.empty()) s.warnings.push_back("fix wirenet: " + warning);
  if (!(s.density >= kMinDensity && s.density <= kMaxDensity))
    s.warnings.push_back("fix wirenet: density " + fmt(s.density) + " is not a solid's in kg/m^3 (steel: 7850)");
  if (!(norm2(s.normal) > 0.0)) in.fail("'normal' must not be the zero vector");
  if (!(norm2(s.up) > 0.0)) in.fail("'up' must not be the zero vector");

  normalise3(s.normal);
  const double up_n = s.up[0] * s.normal[0] + s.up[1] * s.normal[1] + s.up[2] * s.normal[2];
  const double ev[3] = {s.up[0] - up_n * s.normal[0], s.up[1] - up_n * s.normal[1], s.up[2] - up_n * s.normal[2]};
  if (norm2(ev) < 1e-12 * norm2(s.up)) in.fail("'up' must not be parallel to 'normal'");
  return s;
}

void wirenet_frame(const WirenetSettings &s, double eu[3], double ev[3])
{
  const double *n = s.normal;
  const double up_n = s.up[0] * n[0] + s.up[1] * n[1] + s.up[2] * n[2];
  for (int k = 0; k < 3; ++k) ev[k] = s.up[k] - up_n * n[k];
  normalise3(ev);
  eu[0] = ev[1] * n[2] - ev[2] * n[1];
  eu[1] = ev[2] * n[0] - ev[0] * n[2];
  eu[2] = ev[0] * n[1] - ev[1] * n[0];
}

void wirenet_point(const WirenetSettings &s, const double eu[3], const double ev[3], double u, double v, double x[3])
{
  for (int k = 0; k < 3; ++k) x[k] = s.origin[k] + u * eu[k] + (s.gap + v) * ev[k];
}

}  // namespace flexnet
