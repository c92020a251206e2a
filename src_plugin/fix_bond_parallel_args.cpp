/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's arguments (see fix_bond_parallel_args.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include "sphere.h"
#include "style_args.h"

namespace flexnet {

namespace {

// Softer than any wire material (steel 2e11 Pa, the softened test nets 2e9): a warning.
const double kMinWireModulus = 1e6;
// More sub-steps than this in 'substep n' is a typing error, not a run.
const long kMaxSubsteps = 100000;

// The fix's keywords: a word after 'from', 'file' or substep's count that is one of them means
// the value was left out.
bool is_keyword(const std::string &word)
{
  static const char *const keywords[] = {"kn",       "ks",        "youngs",  "shear",   "radius", "damping",
                                         "strength", "max_bonds", "dtcheck", "substep", "from",   "file",
                                         "idle",     "coupling",  "inertia", "wire",    "slack",  "hinges"};
  for (size_t k = 0; k < sizeof(keywords) / sizeof(keywords[0]); ++k)
    if (word == keywords[k]) return true;
  return false;
}

}  // namespace

BondParallelSettings::BondParallelSettings()
    : modulus_mode(false), kn_or_e(-1.0), ks_or_g(-1.0), lambda(1.0), zeta_n(0.0), zeta_t(0.0), zeta_r(0.0),
      sigma_c(0.0), tau_c(0.0), maxbond(4), dt_error(true), substep_request(0), idle_v(0.0), idle_a(0.0), inertia(1.0),
      coupling(kCouplingHeld), wire_diameter(0.0), slack(false), hinge_kept(1.0), axial_break(false)
{
}

BondParallelSettings parse_bond_parallel_args(const std::vector<std::string> &args)
{
  BondParallelSettings s;
  ArgReader in("bond/parallel", args);
  bool have_k = false, have_moduli = false, have_coupling = false, have_inertia = false, have_radius = false;
  while (!in.done()) {
    const std::string key = in.word();
    if (key == "kn" || key == "ks" || key == "youngs" || key == "shear") {
      const double value = in.number(key, POSITIVE);
      if (key == "kn" || key == "youngs")
        s.kn_or_e = value;
      else
        s.ks_or_g = value;
      if (key == "kn" || key == "ks")
        have_k = true;
      else
        have_moduli = true;
    } else if (key == "radius") {
      s.lambda = in.number("radius", POSITIVE);
      have_radius = true;
    } else if (key == "wire") {
      s.wire_diameter = in.number("wire", POSITIVE);
    } else if (key == "slack") {
      const std::string value = in.word();
      if (value != "yes" && value != "no") in.fail("'slack' expects yes or no, got '" + value + "'");
      s.slack = value == "yes";
    } else if (key == "breaks") {
      const std::string value = in.word();
      if (value != "peripheral" && value != "axial")
        in.fail("'breaks' expects peripheral or axial, got '" + value + "'");
      s.axial_break = value == "axial";
    } else if (key == "hinges") {
      if (in.done() || is_keyword(*in.peek()))
        in.fail("'hinges' needs a group and the fraction of moment stiffness kept");
      s.hinge_group = in.word();
      s.hinge_kept = in.number("hinges", NON_NEGATIVE);
      if (s.hinge_kept > 1.0)
        in.fail("'hinges' keeps a fraction of the moment stiffness between 0 (a pin) and 1 (welded), got " +
                fmt(s.hinge_kept));
    } else if (key == "damping") {
      s.zeta_n = in.number("damping", NON_NEGATIVE);
      s.zeta_t = in.number("damping", NON_NEGATIVE);
      s.zeta_r = in.number("damping", NON_NEGATIVE);
    } else if (key == "strength") {
      s.sigma_c = in.number("strength", NON_NEGATIVE);
      s.tau_c = in.number("strength", NON_NEGATIVE);
    } else if (key == "max_bonds") {
      s.maxbond = in.integer("max_bonds", 1);
    } else if (key == "dtcheck") {
      const std::string value = in.word();
      if (value != "error" && value != "warn") in.fail("'dtcheck' expects error or warn, got '" + value + "'");
      s.dt_error = value == "error";
    } else if (key == "substep") {
      const std::string value = in.word();
      if (value == "auto") {
        s.substep_request = -1;
      } else {
        char *end = NULL;
        const long n = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || n < 1 || n > kMaxSubsteps)
          in.fail("'substep' expects auto or a positive integer, got '" + value + "'");
        s.substep_request = static_cast<int>(n);
      }
      if (in.done() || is_keyword(*in.peek()))
        in.fail("'substep' needs the group of atoms to integrate after its count");
      s.substep_group = in.word();
    } else if (key == "idle") {
      s.idle_v = in.number("idle", NON_NEGATIVE);  // 0: never idle
      s.idle_a = in.number("idle", NON_NEGATIVE);
    } else if (key == "inertia") {
      s.inertia = in.number("inertia", POSITIVE);
      have_inertia = true;
    } else if (key == "coupling") {
      const std::string value = in.word();
      if (value == "held")
        s.coupling = kCouplingHeld;
      else if (value == "linear")
        s.coupling = kCouplingLinear;
      else if (value == "contact")
        s.coupling = kCouplingContact;
      else
        in.fail("'coupling' expects held, linear or contact, got '" + value + "'");
      have_coupling = true;
    } else if (key == "from" || key == "file") {
      if (in.done() || is_keyword(*in.peek())) in.fail("missing value for '" + key + "'");
      (key == "from" ? s.source_fix : s.source_file) = in.word();
    } else {
      in.fail("unknown keyword '" + key + "'");
    }
  }
  if (have_k && have_moduli) in.fail("give either 'kn' and 'ks' or 'youngs' and 'shear', not both");
  if (s.kn_or_e < 0.0)
    in.fail(have_moduli ? "'youngs' (Pa) is required with 'shear'"
                        : "normal stiffness 'kn' (Pa/m) or 'youngs' (Pa) is required");
  if (s.ks_or_g < 0.0)
    in.fail(have_moduli ? "'shear' (Pa) is required with 'youngs'"
                        : "shear stiffness 'ks' (Pa/m) is required with 'kn'");
  if (!s.source_fix.empty() && !s.source_file.empty()) in.fail("give 'from' or 'file', not both");
  if (have_radius && s.wire_diameter > 0.0)
    in.fail("give 'radius' (a multiple of the particle radius) or 'wire' (a diameter in m), not both");
  if (s.idle_v > 0.0 && s.substep_request == 0)
    in.fail("'idle' needs 'substep': only a net this fix integrates can skip its sub-steps");
  if (have_inertia && s.substep_request == 0)
    in.fail("'inertia' needs 'substep': it scales the rotational inertia of the atoms this fix integrates");
  if (have_coupling && s.substep_request == 0)
    in.fail("'coupling' needs 'substep': it is how the sub-steps see the other forces");
  s.modulus_mode = have_moduli;
  const std::string me = "fix bond/parallel: ";
  if (have_moduli && (s.kn_or_e < kMinWireModulus || s.ks_or_g < kMinWireModulus))
    s.warnings.push_back(me + "'youngs' " + fmt(s.kn_or_e) + " and 'shear' " + fmt(s.ks_or_g) +
                         " Pa: below 1e6 Pa is softer than any wire (steel 2e11 and 8e10 Pa); moduli are in Pa");
  if (s.wire_diameter > 0.1)
    s.warnings.push_back(me + "'wire' " + fmt(s.wire_diameter) +
                         " m is a bar, not a wire (a mesh's wires are a few mm; lengths are in m)");
  if (s.lambda > 1.0)
    s.warnings.push_back(me + "'radius' " + fmt(s.lambda) +
                         " makes the bond wider than the smaller particle (P&C 2004 use 1 or less)");
  if (s.zeta_n > 1.0 || s.zeta_t > 1.0 || s.zeta_r > 1.0)
    s.warnings.push_back(me + "a 'damping' ratio above 1 overdamps the bonds (ratios are fractions "
                              "of critical damping)");
  return s;
}

ParallelBondParams bond_params(const BondParallelSettings &s, double length0, double mi, double mj, double ri,
                               double rj, bool hinged)
{
  ParallelBondParams p;
  const double per_length = s.modulus_mode ? 1.0 / length0 : 1.0;
  p.kn = s.kn_or_e * per_length;
  p.ks = s.ks_or_g * per_length;
  p.lambda = s.lambda;
  p.sigma_c = s.sigma_c;
  p.tau_c = s.tau_c;
  p.damp_n = p.damp_t = p.damp_r = 0.0;
  p.wire_radius = 0.5 * s.wire_diameter;
  p.hinge = hinged ? 1.0 - s.hinge_kept : 0.0;
  p.slack = s.slack ? 1.0 : 0.0;
  p.axial_break = s.axial_break ? 1.0 : 0.0;
  if (s.damped()) {
    // damping ratios of the two-body oscillators: c = 2 zeta sqrt(m_eff k)
    const double m_eff = mi * mj / (mi + mj);
    const double i_eff = s.inertia * sphere_inertia(m_eff, std::min(ri, rj));
    const ParallelBondModes k = parallel_bond_stiffness(p, ri, rj);
    p.damp_n = 2.0 * s.zeta_n * std::sqrt(m_eff * k.axial);
    p.damp_t = 2.0 * s.zeta_t * std::sqrt(m_eff * k.shear);
    p.damp_r = 2.0 * s.zeta_r * std::sqrt(i_eff * k.bending);
  }
  return p;
}

}  // namespace flexnet
