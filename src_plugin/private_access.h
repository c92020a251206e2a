/* ----------------------------------------------------------------------
   liggghts-flexnet: the one place that reaches private LIGGGHTS members.

   Modify::fix_map (style name -> creator) is private in LIGGGHTS 3.8 and the
   library offers no plugin hook, yet lmp_auto must add its fix styles to it
   (and its command check_vars to Input's protected command_map);
   LAMMPS::help() (the -h listing) is private too, and lmp_auto calls it once
   its styles exist, to list them after LIGGGHTS's own. PairGran's list of
   contact-history values is protected, and the own contact loop must find
   the tangential spring in it (history_offset).
   C++ allows an explicit template instantiation to name a private member
   ([temp.explicit]/12, C++11 14.7.2p12); the instantiations below store a
   pointer-to-member in a friend function, which lmp_auto then calls.
   Nothing else in the package touches LIGGGHTS internals this way.
------------------------------------------------------------------------- */

#ifndef FLEXNET_PRIVATE_ACCESS_H
#define FLEXNET_PRIVATE_ACCESS_H

#include <map>
#include <string>
#include <vector>
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair_gran.h"

namespace flexnet {

typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef std::map<std::string, FixCreator> FixMap;

struct ModifyFixMapTag {
  typedef FixMap *LAMMPS_NS::Modify::*type;
  friend type member_pointer(ModifyFixMapTag);
};

template <typename Tag, typename Tag::type Member>
struct PrivateMember {
  friend typename Tag::type member_pointer(Tag) { return Member; }
};

template struct PrivateMember<ModifyFixMapTag, &LAMMPS_NS::Modify::fix_map>;

struct LammpsHelpTag {
  typedef void (LAMMPS_NS::LAMMPS::*type)();
  friend type member_pointer(LammpsHelpTag);
};

template struct PrivateMember<LammpsHelpTag, &LAMMPS_NS::LAMMPS::help>;

// LIGGGHTS's -h listing of its styles, on the instance's screen.
inline void print_help(LAMMPS_NS::LAMMPS *lmp)
{
  (lmp->*member_pointer(LammpsHelpTag()))();
}

// The fix-style table of a Modify instance.
inline FixMap &fix_map(LAMMPS_NS::Modify *modify)
{
  return *(modify->*member_pointer(ModifyFixMapTag()));
}

typedef void (*CommandCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef std::map<std::string, CommandCreator> CommandMap;

struct InputCommandMapTag {
  typedef CommandMap *LAMMPS_NS::Input::*type;
  friend type member_pointer(InputCommandMapTag);
};

template struct PrivateMember<InputCommandMapTag, &LAMMPS_NS::Input::command_map>;

// The command table of an Input instance (commands such as run; `clear` keeps it).
inline CommandMap &command_map(LAMMPS_NS::Input *input)
{
  return *(input->*member_pointer(InputCommandMapTag()));
}

// A protected member is reachable through a class derived from its owner (never instantiated).
struct PairGranHistory : LAMMPS_NS::PairGran {
  static int offset(LAMMPS_NS::PairGran *pg, const std::string &name)
  {
    const std::vector<HistoryArg> &values = pg->*(&PairGranHistory::history_arg);
    for (size_t k = 0; k < values.size(); ++k)
      if (values[k].name == name) return static_cast<int>(k);
    return -1;
  }
};

// Where the contact-history value `name` sits among a granular pair style's (-1: nowhere).
inline int history_offset(LAMMPS_NS::PairGran *pg, const std::string &name)
{
  return PairGranHistory::offset(pg, name);
}

}  // namespace flexnet

#endif
