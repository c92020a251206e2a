/* ----------------------------------------------------------------------
   liggghts-flexnet: the command check_vars (see check_vars.h).
------------------------------------------------------------------------- */

#include "check_vars.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include "check_vars_kernel.h"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "style_io.h"
#include "variable.h"

namespace flexnet {

namespace {

// The value of a variable as the deck would substitute it, if it is one whose value is text.
bool lookup(LAMMPS_NS::LAMMPS *lmp, const std::string &name, std::string &value)
{
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const char *found = lmp->input->variable->retrieve(&buffer[0]);
  if (!found) return false;
  value = found;
  return true;
}

// The names declared by `path` and, recursively, by the files it includes.
void collect(LAMMPS_NS::LAMMPS *lmp, const std::string &path, std::set<std::string> &visited,
             std::set<std::string> &names)
{
  if (!visited.insert(path).second) return;
  std::ifstream in(path.c_str());
  if (!in) lmp->error->all(FLERR, ("check_vars: cannot read '" + path + "', which the deck includes").c_str());
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> commands = deck_commands(text.str());
  for (const std::string &name : declared_names(commands)) names.insert(name);
  for (std::string include : included_paths(commands)) {
    if (!substitute_vars(include, [&](const std::string &n, std::string &v) { return lookup(lmp, n, v); }))
      lmp->error->all(FLERR, ("check_vars: the include '" + include + "' of '" + path +
                              "' names a variable not yet defined: put check_vars after it is")
                                 .c_str());
    collect(lmp, include, visited, names);
  }
}

}  // namespace

void check_vars_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **)
{
  if (narg != 0) lmp->error->all(FLERR, "check_vars: takes no arguments");
  std::string input, settings;
  if (!lookup(lmp, "lmp_auto_input", input) || !lookup(lmp, "lmp_auto_vars", settings))
    lmp->error->all(FLERR, "check_vars: needs lmp_auto (it reads the -in file and -var settings lmp_auto records)");
  if (input == "stdin") {
    warn(lmp, "check_vars: the deck comes from standard input, whose files are unknown: -var names not checked");
    return;
  }
  std::set<std::string> visited, declared;
  collect(lmp, input, visited, declared);
  const std::vector<std::string> known(declared.begin(), declared.end());
  for (const std::string &name : command_line_names(settings)) {
    if (name == "lmp_auto_input" || name == "lmp_auto_vars" || declared.count(name)) continue;
    const std::string nearest = nearest_name(name, known);
    lmp->error->all(FLERR, ("check_vars: unknown variable '" + name + "' given with -var: " + input +
                            " and the files it includes declare no such variable" +
                            (nearest.empty() ? std::string() : "; did you mean '" + nearest + "'?"))
                               .c_str());
  }
}

}  // namespace flexnet
