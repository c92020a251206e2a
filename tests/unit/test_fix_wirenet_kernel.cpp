// Unit tests of the rhombic wire-mesh topology (src_plugin/fix_wirenet_kernel.h).
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "fix_wirenet_kernel.h"

namespace {

flexnet::RhombicNetSpec paper_net()
{
  // Table 4: 1.5 m x 1.45 m, 75 mm mesh, 15 mm spacing, wires at +-45 degrees
  flexnet::RhombicNetSpec spec = {1.5, 1.45, 0.075, 0.015, 45.0};
  return spec;
}

TEST(RhombicNet, PaperNetCounts)
{
  const flexnet::RhombicNet net = flexnet::build_rhombic_net(paper_net());
  // The paper reports 3310 particles and 3698 bonds; the full 1.5 x 1.45 m rectangle holds more
  // (see the fix's doc page). These counts are also what an independent Python count gives.
  EXPECT_EQ(net.u.size(), 3485u);
  EXPECT_EQ(net.bond_i.size(), 3835u);
}

TEST(RhombicNet, BondsAreOneSpacingLongAndInside)
{
  const flexnet::RhombicNetSpec spec = paper_net();
  const flexnet::RhombicNet net = flexnet::build_rhombic_net(spec);
  for (size_t b = 0; b < net.bond_i.size(); ++b) {
    const double du = net.u[net.bond_j[b]] - net.u[net.bond_i[b]];
    const double dv = net.v[net.bond_j[b]] - net.v[net.bond_i[b]];
    ASSERT_NEAR(std::sqrt(du * du + dv * dv), spec.spacing, 1e-12);
  }
  for (size_t i = 0; i < net.u.size(); ++i) {
    ASSERT_GE(net.u[i], -1e-12);
    ASSERT_LE(net.u[i], spec.width + 1e-12);
    ASSERT_GE(net.v[i], -1e-12);
    ASSERT_LE(net.v[i], spec.height + 1e-12);
  }
}

TEST(RhombicNet, InteriorWireParticlesHaveTwoBondsAndKnotsFour)
{
  const flexnet::RhombicNet net = flexnet::build_rhombic_net(paper_net());
  std::vector<int> degree(net.u.size(), 0);
  for (size_t b = 0; b < net.bond_i.size(); ++b) {
    ++degree[net.bond_i[b]];
    ++degree[net.bond_j[b]];
  }
  int knots = 0;
  for (size_t i = 0; i < net.u.size(); ++i) {
    if (net.edges[i] != 0) continue;  // border particles may have lost neighbours
    if (net.knot[i]) {
      ++knots;
      EXPECT_EQ(degree[i], 4) << "knot " << i;
    } else {
      EXPECT_EQ(degree[i], 2) << "wire particle " << i;
    }
  }
  EXPECT_GT(knots, 300);
}

TEST(RhombicNet, KnotToKnotDistanceIsTheMeshSize)
{
  flexnet::RhombicNetSpec spec = paper_net();
  const flexnet::RhombicNet net = flexnet::build_rhombic_net(spec);
  // the knot at the origin and its neighbour along the wire at +45 degrees
  const double target_u = spec.mesh * std::cos(M_PI / 4), target_v = spec.mesh * std::sin(M_PI / 4);
  bool found_origin = false, found_next = false;
  for (size_t i = 0; i < net.u.size(); ++i) {
    if (!net.knot[i]) continue;
    if (std::fabs(net.u[i]) < 1e-12 && std::fabs(net.v[i]) < 1e-12) found_origin = true;
    if (std::fabs(net.u[i] - target_u) < 1e-12 && std::fabs(net.v[i] - target_v) < 1e-12) found_next = true;
  }
  EXPECT_TRUE(found_origin);
  EXPECT_TRUE(found_next);
}

TEST(RhombicNet, MeshNotMultipleOfSpacingIsRejected)
{
  flexnet::RhombicNetSpec spec = paper_net();
  spec.mesh = 0.08;
  EXPECT_EQ(flexnet::check_rhombic_net(spec), "mesh size 0.08 is not a multiple of the particle spacing 0.015");
  for (double mesh : {0.075, 0.105, 0.135, 0.15}) {
    spec.mesh = mesh;
    EXPECT_EQ(flexnet::check_rhombic_net(spec), "") << mesh;
  }
  spec.mesh = 0.075;
  spec.width = -1.0;
  EXPECT_NE(flexnet::check_rhombic_net(spec).find("width"), std::string::npos);
}

TEST(RhombicNet, DegenerateNetsAreRejected)
{
  // the paper's net is fine; one a thousand times too small (given in km) has no wire segment,
  // one whose mesh is in mm has a single knot and no opening
  flexnet::RhombicNetSpec spec = paper_net();
  EXPECT_EQ(flexnet::check_built_net(spec, flexnet::build_rhombic_net(spec)), "");
  spec.width = spec.height = 0.001;
  const flexnet::RhombicNet tiny = flexnet::build_rhombic_net(spec);
  EXPECT_EQ(tiny.u.size(), 1u);
  EXPECT_NE(flexnet::check_built_net(spec, tiny).find("holds 1 particle(s) and no wire segment"), std::string::npos);
  spec = paper_net();
  spec.mesh = 75.0;
  EXPECT_EQ(flexnet::check_rhombic_net(spec), "");
  EXPECT_NE(flexnet::check_built_net(spec, flexnet::build_rhombic_net(spec)).find("no opening"), std::string::npos);
}

TEST(RhombicNet, TooManyLatticePointsAreRejectedBeforeBuilding)
{
  flexnet::RhombicNetSpec spec = paper_net();
  spec.spacing = 1.5e-5;  // a spacing in m for a net in mm
  spec.mesh = 7.5e-5;
  EXPECT_NE(flexnet::check_rhombic_net(spec).find("lattice points"), std::string::npos);
}

TEST(RhombicNet, WireParticleSizeAgainstSpacingAndMesh)
{
  flexnet::RhombicNetSpec spec = paper_net();  // 10 mm particles 15 mm apart, 75 mm mesh
  std::string warning;
  EXPECT_EQ(flexnet::check_wire_particles(spec, 0.01, warning), "");
  EXPECT_EQ(warning, "");
  EXPECT_EQ(flexnet::check_wire_particles(spec, 0.02, warning), "");
  EXPECT_NE(warning.find("overlap"), std::string::npos);
  EXPECT_EQ(flexnet::check_wire_particles(spec, 0.005, warning), "");
  EXPECT_NE(warning.find("slip between"), std::string::npos);
  EXPECT_NE(flexnet::check_wire_particles(spec, 0.075, warning).find("close the openings"), std::string::npos);
  EXPECT_NE(flexnet::check_wire_particles(spec, 0.031, warning).find("inside its neighbours"), std::string::npos);
}

}  // namespace
