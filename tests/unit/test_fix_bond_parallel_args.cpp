// Unit tests of fix bond/parallel's argument parser and bond coefficients
// (src_plugin/fix_bond_parallel_args.h): the settings each keyword gives, the message of each
// kind of bad input (the style, the keyword and the value named), and the damping of the
// two-body oscillators against its closed form.
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>
#include "fix_bond_parallel_args.h"
#include "split_words.h"
#include "style_args.h"

namespace {

flexnet::BondParallelSettings parse(const std::string &text)
{
  return flexnet::parse_bond_parallel_args(split_words(text));
}

std::string error_of(const std::string &text)
{
  try {
    parse(text);
  } catch (const flexnet::ArgError &e) {
    return e.what();
  }
  return "";
}

TEST(BondParallelArgs, EveryKeyword)
{
  const flexnet::BondParallelSettings s =
      parse("from net youngs 2e11 shear 8e10 radius 0.8 damping 0.05 0.1 0.2 strength 3e8 2e8 max_bonds 6 "
            "dtcheck warn substep auto net_free idle 1e-3 0.01 coupling linear inertia 2.5");
  EXPECT_TRUE(s.modulus_mode);
  EXPECT_EQ(s.kn_or_e, 2e11);
  EXPECT_EQ(s.ks_or_g, 8e10);
  EXPECT_EQ(s.lambda, 0.8);
  EXPECT_EQ(s.zeta_n, 0.05);
  EXPECT_EQ(s.zeta_t, 0.1);
  EXPECT_EQ(s.zeta_r, 0.2);
  EXPECT_EQ(s.sigma_c, 3e8);
  EXPECT_EQ(s.tau_c, 2e8);
  EXPECT_EQ(s.maxbond, 6);
  EXPECT_FALSE(s.dt_error);
  EXPECT_EQ(s.substep_request, -1);
  EXPECT_EQ(s.substep_group, "net_free");
  EXPECT_EQ(s.idle_v, 1e-3);
  EXPECT_EQ(s.idle_a, 0.01);
  EXPECT_EQ(s.coupling, flexnet::kCouplingLinear);
  EXPECT_EQ(s.inertia, 2.5);
  EXPECT_EQ(s.source_fix, "net");
  EXPECT_TRUE(s.source_file.empty());
  EXPECT_TRUE(s.damped());
  EXPECT_TRUE(s.breakable());
  EXPECT_TRUE(s.warnings.empty());
}

TEST(BondParallelArgs, Defaults)
{
  const flexnet::BondParallelSettings s = parse("file pairs.txt kn 1e12 ks 4e11");
  EXPECT_FALSE(s.modulus_mode);
  EXPECT_EQ(s.lambda, 1.0);
  EXPECT_EQ(s.maxbond, 4);
  EXPECT_TRUE(s.dt_error);
  EXPECT_EQ(s.substep_request, 0);
  EXPECT_EQ(s.idle_v, 0.0);
  EXPECT_EQ(s.coupling, flexnet::kCouplingHeld);
  EXPECT_EQ(s.inertia, 1.0);
  EXPECT_EQ(parse("file pairs.txt kn 1e12 ks 4e11 substep 4 net coupling contact").coupling, flexnet::kCouplingContact);
  EXPECT_FALSE(s.damped());
  EXPECT_FALSE(s.breakable());
  EXPECT_EQ(s.source_file, "pairs.txt");
}

TEST(BondParallelArgs, BadInputNamesTheKeywordAndValue)
{
  const std::string p = "fix bond/parallel: ";
  EXPECT_EQ(error_of("from net youngs -2 shear 1e9"), p + "'youngs' must be > 0, got -2");
  EXPECT_EQ(error_of("from net youngs 2e9 shear abc"), p + "'shear' expects a number, got 'abc'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear"), p + "missing value for 'shear'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 max_bonds 2.5"),
            p + "'max_bonds' expects a whole number >= 1, got '2.5'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 dtcheck maybe"),
            p + "'dtcheck' expects error or warn, got 'maybe'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep 0 g"),
            p + "'substep' expects auto or a positive integer, got '0'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep 4"),
            p + "'substep' needs the group of atoms to integrate after its count");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep 4 idle 1e-3 0.01"),
            p + "'substep' needs the group of atoms to integrate after its count");
  EXPECT_EQ(error_of("from youngs 2e9 shear 1e9"), p + "missing value for 'from'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 stiffness 3"), p + "unknown keyword 'stiffness'");
  EXPECT_EQ(error_of("from net kn 1 youngs 2e9 shear 1e9"),
            p + "give either 'kn' and 'ks' or 'youngs' and 'shear', not both");
  EXPECT_EQ(error_of("from net shear 1e9"), p + "'youngs' (Pa) is required with 'shear'");
  EXPECT_EQ(error_of("from net kn 1e12"), p + "shear stiffness 'ks' (Pa/m) is required with 'kn'");
  EXPECT_EQ(error_of("from net file f youngs 2e9 shear 1e9"), p + "give 'from' or 'file', not both");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 idle 1e-3 0.01"),
            p + "'idle' needs 'substep': only a net this fix integrates can skip its sub-steps");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep auto g idle -1 0.01"), p + "'idle' must be >= 0, got -1");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep auto g coupling cubic"),
            p + "'coupling' expects held, linear or contact, got 'cubic'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 coupling held"),
            p + "'coupling' needs 'substep': it is how the sub-steps see the other forces");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 inertia 2.5"),
            p + "'inertia' needs 'substep': it scales the rotational inertia of the atoms this fix integrates");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep auto g inertia 0"), p + "'inertia' must be > 0, got 0");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 substep auto g inertia"), p + "missing value for 'inertia'");
}

TEST(BondParallelArgs, WarningsForLikelyMistakes)
{
  EXPECT_EQ(parse("from net youngs 2e5 shear 8e4").warnings.size(), 1u);  // moduli in MPa?
  EXPECT_EQ(parse("from net youngs 2e9 shear 8e8 radius 1.5").warnings.size(), 1u);
  EXPECT_EQ(parse("from net youngs 2e9 shear 8e8 damping 1.5 0 0").warnings.size(), 1u);
}

// Modulus mode: k = E / L0; the damping of each mode is 2 zeta sqrt(m_eff k_mode), with
// m_eff = m_i m_j / (m_i + m_j) and, for bending, the inertia 2/5 m_eff r_min^2 (times F of
// 'inertia').
TEST(BondParallelArgs, CoefficientsOfOneBond)
{
  const flexnet::BondParallelSettings s = parse("from net youngs 2e11 shear 8e10 damping 0.05 0.1 0.2");
  const double L0 = 0.015, mi = 4e-3, mj = 6e-3, ri = 0.005, rj = 0.004;
  const flexnet::ParallelBondParams p = flexnet::bond_params(s, L0, mi, mj, ri, rj);
  EXPECT_DOUBLE_EQ(p.kn, 2e11 / L0);
  EXPECT_DOUBLE_EQ(p.ks, 8e10 / L0);
  const double m_eff = mi * mj / (mi + mj), R = rj, A = M_PI * R * R, I = 0.25 * M_PI * R * R * R * R;
  EXPECT_NEAR(p.damp_n, 2.0 * 0.05 * std::sqrt(m_eff * p.kn * A), 1e-12 * p.damp_n);
  EXPECT_NEAR(p.damp_t, 2.0 * 0.1 * std::sqrt(m_eff * p.ks * A), 1e-12 * p.damp_t);
  EXPECT_NEAR(p.damp_r, 2.0 * 0.2 * std::sqrt(0.4 * m_eff * rj * rj * p.kn * I), 1e-12 * p.damp_r);
  // 'inertia F' scales the rotational inertia, so the bending damping by sqrt(F), not the others
  const flexnet::ParallelBondParams heavy = flexnet::bond_params(
      parse("from net youngs 2e11 shear 8e10 damping 0.05 0.1 0.2 substep auto g inertia 4"), L0, mi, mj, ri, rj);
  EXPECT_NEAR(heavy.damp_r, 2.0 * p.damp_r, 1e-12 * p.damp_r);
  EXPECT_DOUBLE_EQ(heavy.damp_n, p.damp_n);
  EXPECT_DOUBLE_EQ(heavy.damp_t, p.damp_t);
  const flexnet::ParallelBondParams undamped =
      flexnet::bond_params(parse("from net kn 1e12 ks 4e11"), L0, mi, mj, ri, rj);
  EXPECT_EQ(undamped.kn, 1e12);
  EXPECT_EQ(undamped.damp_n, 0.0);
}

// The wire options: 'wire D' sets the bond's radius to D/2 whatever the particles' size,
// 'slack yes' a cable's tension-only axial force, 'hinges G f' keeps f of the moment stiffness
// (and so sqrt(f) of the rotational damping) of the bonds that touch group G.
TEST(BondParallelArgs, WireSlackAndHinges)
{
  const flexnet::BondParallelSettings s =
      parse("from net youngs 2e11 shear 8e10 damping 0.05 0.05 0.2 wire 0.0025 slack yes hinges net_knots 0.25");
  EXPECT_EQ(s.wire_diameter, 0.0025);
  EXPECT_TRUE(s.slack);
  EXPECT_EQ(s.hinge_group, "net_knots");
  EXPECT_EQ(s.hinge_kept, 0.25);
  EXPECT_TRUE(s.warnings.empty());
  const double L0 = 0.015, m = 4e-3, r = 0.005;
  const flexnet::ParallelBondParams welded = flexnet::bond_params(s, L0, m, m, r, r, false);
  const flexnet::ParallelBondParams hinged = flexnet::bond_params(s, L0, m, m, r, r, true);
  EXPECT_EQ(welded.wire_radius, 0.00125);
  EXPECT_EQ(welded.slack, 1.0);
  EXPECT_EQ(welded.hinge, 0.0);
  EXPECT_DOUBLE_EQ(hinged.hinge, 0.75);
  const flexnet::ParallelBondModes kw = flexnet::parallel_bond_stiffness(welded, r, r);
  const flexnet::ParallelBondModes kh = flexnet::parallel_bond_stiffness(hinged, r, r);
  const double R = 0.00125, A = M_PI * R * R;
  EXPECT_DOUBLE_EQ(kw.axial, 2e11 / L0 * A);  // the wire's section, not the 5 mm particle's
  EXPECT_DOUBLE_EQ(kh.axial, kw.axial);
  EXPECT_DOUBLE_EQ(kh.shear, kw.shear);
  EXPECT_DOUBLE_EQ(kh.bending, 0.25 * kw.bending);
  EXPECT_DOUBLE_EQ(kh.twisting, 0.25 * kw.twisting);
  EXPECT_NEAR(hinged.damp_r, 0.5 * welded.damp_r, 1e-12 * welded.damp_r);
  EXPECT_DOUBLE_EQ(hinged.damp_n, welded.damp_n);
  // a pin: no moment stiffness, no rotational damping
  const flexnet::ParallelBondParams pin = flexnet::bond_params(
      parse("from net youngs 2e11 shear 8e10 damping 0.05 0.05 0.2 hinges all 0"), L0, m, m, r, r, true);
  EXPECT_EQ(pin.hinge, 1.0);
  EXPECT_EQ(pin.damp_r, 0.0);
  EXPECT_EQ(flexnet::parallel_bond_stiffness(pin, r, r).bending, 0.0);
  // defaults: no wire radius, tension and compression, no hinge
  const flexnet::BondParallelSettings d = parse("from net youngs 2e11 shear 8e10");
  EXPECT_EQ(d.wire_diameter, 0.0);
  EXPECT_FALSE(d.slack);
  EXPECT_TRUE(d.hinge_group.empty());
  const flexnet::ParallelBondParams plain = flexnet::bond_params(d, L0, m, m, r, r, true);
  EXPECT_EQ(plain.hinge, 0.0);
  EXPECT_EQ(plain.wire_radius, 0.0);
  EXPECT_EQ(plain.slack, 0.0);
}

TEST(BondParallelArgs, BadWireOptionsNameTheKeyword)
{
  const std::string p = "fix bond/parallel: ";
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 wire 0"), p + "'wire' must be > 0, got 0");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 wire 0.002 radius 0.5"),
            p + "give 'radius' (a multiple of the particle radius) or 'wire' (a diameter in m), not both");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 slack maybe"), p + "'slack' expects yes or no, got 'maybe'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 hinges knots 1.5"),
            p + "'hinges' keeps a fraction of the moment stiffness between 0 (a pin) and 1 (welded), got 1.5");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 hinges knots"), p + "missing value for 'hinges'");
  EXPECT_EQ(error_of("from net youngs 2e9 shear 1e9 hinges slack yes"),
            p + "'hinges' needs a group and the fraction of moment stiffness kept");
  EXPECT_EQ(parse("from net youngs 2e9 shear 8e8 wire 2.5").warnings.size(), 1u);  // mm read as m
}

}  // namespace
