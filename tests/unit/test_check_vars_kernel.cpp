// Unit tests of check_vars' pure parts (src_plugin/check_vars_kernel.h): a deck's commands with
// continuations and comments, the names it declares and the files it includes, substitution,
// the command line's names and the nearest declared name.
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>
#include "check_vars_kernel.h"

namespace {

const char *const kDeck = "variable mesh   index 0.075   # mesh size (m)\n"
                          "variable anchor index \"left right # not a comment\"\n"
                          "# variable commented index 1\n"
                          "if \"${rigid} > 0\" then &\n"
                          "  \"variable inside string yes\"   # not declared by a variable command\n"
                          "include         ${root}/cases/common/in.nets   # the nets\n"
                          "  variable indented equal 2*${mesh}\n";

TEST(CheckVars, DeclaredNamesAndIncludes)
{
  const std::vector<std::string> commands = flexnet::deck_commands(kDeck);
  EXPECT_EQ(commands.size(), 6u);  // the if and its continuation are one command
  const std::vector<std::string> names = flexnet::declared_names(commands);
  const std::vector<std::string> expected = {"mesh", "anchor", "indented"};
  EXPECT_EQ(names, expected);
  const std::vector<std::string> includes = flexnet::included_paths(commands);
  ASSERT_EQ(includes.size(), 1u);
  EXPECT_EQ(includes[0], "${root}/cases/common/in.nets");
}

TEST(CheckVars, Substitution)
{
  const std::map<std::string, std::string> values = {{"root", "."}, {"r", "/x"}};
  const auto lookup = [&](const std::string &name, std::string &value) {
    const auto it = values.find(name);
    if (it == values.end()) return false;
    value = it->second;
    return true;
  };
  std::string path = "${root}/cases/in.nets";
  EXPECT_TRUE(flexnet::substitute_vars(path, lookup));
  EXPECT_EQ(path, "./cases/in.nets");
  std::string short_name = "$r/in.a";
  EXPECT_TRUE(flexnet::substitute_vars(short_name, lookup));
  EXPECT_EQ(short_name, "/x/in.a");
  std::string unknown = "${nowhere}/in.a";
  EXPECT_FALSE(flexnet::substitute_vars(unknown, lookup));
  EXPECT_EQ(unknown, "${nowhere}/in.a");
}

TEST(CheckVars, CommandLineNames)
{
  const std::vector<std::string> names =
      flexnet::command_line_names("mesh=0.15 anchor=left right top out=cases/x seed_grains=1000003");
  const std::vector<std::string> expected = {"mesh", "anchor", "out", "seed_grains"};
  EXPECT_EQ(names, expected);
  EXPECT_TRUE(flexnet::command_line_names("none").empty());
}

TEST(CheckVars, NearestName)
{
  EXPECT_EQ(flexnet::edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(flexnet::edit_distance("", "abc"), 3);
  const std::vector<std::string> known = {"desc_file", "mesh", "mass", "seed_grains", "mu_s"};
  EXPECT_EQ(flexnet::nearest_name("mesh_size", known), "mesh");    // a word added
  EXPECT_EQ(flexnet::nearest_name("mesj", known), "mesh");         // a letter wrong
  EXPECT_EQ(flexnet::nearest_name("seed", known), "seed_grains");  // a word cut
  EXPECT_EQ(flexnet::nearest_name("x", {}), "");
}

}  // namespace
