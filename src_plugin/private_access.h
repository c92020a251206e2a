/* ----------------------------------------------------------------------
   liggghts-flexnet: the one place that reaches a private LIGGGHTS member.

   Modify::fix_map (style name -> creator) is private in LIGGGHTS 3.8 and the
   library offers no plugin hook, yet lmp_auto must add its fix styles to it.
   C++ allows an explicit template instantiation to name a private member
   ([temp.explicit]/12, C++11 14.7.2p12); the instantiation below stores a
   pointer-to-member in a friend function, which lmp_auto then calls.
   Nothing else in the package touches LIGGGHTS internals this way.
------------------------------------------------------------------------- */

#ifndef FLEXNET_PRIVATE_ACCESS_H
#define FLEXNET_PRIVATE_ACCESS_H

#include <map>
#include <string>
#include "modify.h"

namespace flexnet {

typedef LAMMPS_NS::Fix *(*FixCreator)(LAMMPS_NS::LAMMPS *, int, char **);
typedef std::map<std::string, FixCreator> FixMap;

struct ModifyFixMapTag {
  typedef FixMap *LAMMPS_NS::Modify::*type;
  friend type member_pointer(ModifyFixMapTag);
};

template<typename Tag, typename Tag::type Member>
struct PrivateMember {
  friend typename Tag::type member_pointer(Tag) { return Member; }
};

template struct PrivateMember<ModifyFixMapTag, &LAMMPS_NS::Modify::fix_map>;

// The fix-style table of a Modify instance.
inline FixMap &fix_map(LAMMPS_NS::Modify *modify)
{
  return *(modify->*member_pointer(ModifyFixMapTag()));
}

}  // namespace flexnet

#endif
