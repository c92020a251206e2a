/* ----------------------------------------------------------------------
   liggghts-flexnet: the command check_vars (doc/check_vars.md) as pure
   functions with no LIGGGHTS dependency (tests/unit/): the variables a deck
   declares, the files it includes, the command line's -var names, and the
   nearest declared name to a misspelt one.
------------------------------------------------------------------------- */

#ifndef FLEXNET_CHECK_VARS_KERNEL_H
#define FLEXNET_CHECK_VARS_KERNEL_H

#include <functional>
#include <string>
#include <vector>

namespace flexnet {

/* The commands of an input text, one per entry: '&' at a line's end joins the next line to it
   (as LIGGGHTS does), and a '#' outside quotes starts a comment. */
std::vector<std::string> deck_commands(const std::string &text);

// The names the commands declare (`variable NAME ...`) and the files they include
// (`include PATH`, as written: variables not yet substituted).
std::vector<std::string> declared_names(const std::vector<std::string> &commands);
std::vector<std::string> included_paths(const std::vector<std::string> &commands);

/* `text` with ${name} and $x (one letter) replaced by lookup(name, value); false (and text
   unchanged) when a name is not known to lookup. */
bool substitute_vars(std::string &text, const std::function<bool(const std::string &, std::string &)> &lookup);

// The names of lmp_auto's "name=value name2=value2 ..." (a value may hold spaces); "none": no name.
std::vector<std::string> command_line_names(const std::string &settings);

// The edit (Levenshtein) distance between two words.
int edit_distance(const std::string &a, const std::string &b);

/* The candidate name most likely meant: the longest that name starts with or that starts with
   name, else the nearest by edit distance (the first of equals); "" without candidates. */
std::string nearest_name(const std::string &name, const std::vector<std::string> &candidates);

}  // namespace flexnet

#endif
