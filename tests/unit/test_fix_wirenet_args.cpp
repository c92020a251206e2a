// Unit tests of fix wirenet's argument parser and frame (src_plugin/fix_wirenet_args.h): the
// settings each keyword gives, the message of each kind of bad input (the style, the keyword
// and the value named), and the net's plane in the box.
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>
#include "fix_wirenet_args.h"
#include "split_words.h"
#include "style_args.h"

namespace {

const char *const kNet = "type 5 origin 2.0 -0.75 0.0 normal 2 0 0 width 1.5 height 1.45 mesh 0.075 spacing 0.015 "
                         "diameter 0.01 density 7650";

flexnet::WirenetSettings parse(const std::string &text, int ntypes = 5)
{
  return flexnet::parse_wirenet_args(split_words(text), ntypes);
}

std::string error_of(const std::string &text, int ntypes = 5)
{
  try {
    parse(text, ntypes);
  } catch (const flexnet::ArgError &e) {
    return e.what();
  }
  return "";
}

TEST(WirenetArgs, EveryKeyword)
{
  const flexnet::WirenetSettings s = parse(std::string(kNet) + " angle 40 up 0 0 2 anchor left right top gap 0.05");
  EXPECT_EQ(s.type, 5);
  EXPECT_EQ(s.spec.width, 1.5);
  EXPECT_EQ(s.spec.height, 1.45);
  EXPECT_EQ(s.spec.mesh, 0.075);
  EXPECT_EQ(s.spec.spacing, 0.015);
  EXPECT_EQ(s.spec.alpha_deg, 40.0);
  EXPECT_EQ(s.diameter, 0.01);
  EXPECT_EQ(s.density, 7650.0);
  EXPECT_EQ(s.gap, 0.05);
  EXPECT_EQ(s.origin[0], 2.0);
  EXPECT_EQ(s.origin[1], -0.75);
  EXPECT_EQ(s.normal[0], 1.0);  // made a unit vector
  EXPECT_EQ(s.anchor_mask, flexnet::EDGE_LEFT | flexnet::EDGE_RIGHT | flexnet::EDGE_TOP);
  EXPECT_FALSE(s.anchor_all);
  EXPECT_TRUE(s.anchored(flexnet::EDGE_TOP));
  EXPECT_FALSE(s.anchored(flexnet::EDGE_BOTTOM));
  EXPECT_FALSE(s.anchored(0));
  EXPECT_TRUE(s.warnings.empty());
}

TEST(WirenetArgs, DefaultsAndAnchorWords)
{
  const flexnet::WirenetSettings s = parse(kNet);
  EXPECT_EQ(s.spec.alpha_deg, 45.0);
  EXPECT_EQ(s.gap, 0.0);
  EXPECT_EQ(s.up[2], 1.0);
  EXPECT_EQ(s.anchor_mask, 0);
  EXPECT_TRUE(parse(std::string(kNet) + " anchor all").anchored(0));
  EXPECT_FALSE(parse(std::string(kNet) + " anchor none gap 0.1").anchored(flexnet::EDGE_LEFT));
  EXPECT_EQ(parse(std::string(kNet) + " anchor none gap 0.1").gap, 0.1);
  // an edge list ends at the next keyword
  EXPECT_EQ(parse(std::string(kNet) + " anchor bottom gap 0.1").anchor_mask, flexnet::EDGE_BOTTOM);
}

TEST(WirenetArgs, BadInputNamesTheKeywordAndValue)
{
  const std::string p = "fix wirenet: ";
  EXPECT_EQ(error_of(std::string(kNet) + " colour red"), p + "unknown keyword 'colour'");
  EXPECT_EQ(error_of(std::string(kNet) + " anchor sideways"),
            p + "'anchor' expects none, all, or edges among left right bottom top");
  EXPECT_EQ(error_of(std::string(kNet), 4), p + "'type' must be an existing atom type (1-4), got 5");
  EXPECT_EQ(error_of("type 0 origin 0 0 0 normal 1 0 0"), p + "'type' expects a whole number >= 1, got '0'");
  EXPECT_EQ(error_of("origin 0 0 0 normal 1 0 0"), p + "'type' is required (the atom type of the net's particles)");
  EXPECT_EQ(error_of("type 5 normal 1 0 0 width 1 height 1 mesh 0.075 spacing 0.015 diameter 0.01 density 7650"),
            p + "'origin' and 'normal' are required");
  EXPECT_EQ(error_of(std::string(kNet) + " gap -0.1"), p + "'gap' must be >= 0");
  EXPECT_EQ(error_of(std::string(kNet) + " width abc"), p + "'width' expects a number, got 'abc'");
  EXPECT_EQ(error_of(std::string(kNet) + " mesh 0.08"),
            p + "mesh size 0.08 is not a multiple of the particle spacing 0.015");
  EXPECT_EQ(error_of(std::string(kNet) + " diameter 0.09"),
            p + "diameter 0.09 m is not smaller than the mesh size 0.075 m: the particles close the openings");
  EXPECT_EQ(error_of(std::string(kNet) + " normal 0 0 0"), p + "'normal' must not be the zero vector");
  EXPECT_EQ(error_of(std::string(kNet) + " up 3 0 0"), p + "'up' must not be parallel to 'normal'");
  EXPECT_EQ(error_of(std::string(kNet) + " origin 1 2"), p + "missing value for 'origin'");
}

TEST(WirenetArgs, WarningsForLikelyMistakes)
{
  EXPECT_EQ(parse(std::string(kNet) + " density 7.65").warnings.size(), 1u);   // g/cm^3
  EXPECT_EQ(parse(std::string(kNet) + " diameter 0.02").warnings.size(), 1u);  // particles overlap
}

// The frame is right-handed and orthonormal, e_v the 'up' projected on the plane.
TEST(WirenetArgs, FrameOfATiltedPlane)
{
  const flexnet::WirenetSettings s = parse(std::string(kNet) + " normal 1 0 1 up 0 0 1 gap 0.1");
  double eu[3], ev[3];
  flexnet::wirenet_frame(s, eu, ev);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(ev[0], -h, 1e-15);
  EXPECT_NEAR(ev[2], h, 1e-15);
  EXPECT_NEAR(eu[1], 1.0, 1e-15);  // e_u = e_v x n
  EXPECT_NEAR(eu[0] * s.normal[0] + eu[1] * s.normal[1] + eu[2] * s.normal[2], 0.0, 1e-15);
  double x[3];
  flexnet::wirenet_point(s, eu, ev, 0.5, 0.2, x);
  EXPECT_NEAR(x[0], 2.0 - 0.3 * h, 1e-12);
  EXPECT_NEAR(x[1], -0.75 + 0.5, 1e-12);
  EXPECT_NEAR(x[2], 0.3 * h, 1e-12);
}

}  // namespace
