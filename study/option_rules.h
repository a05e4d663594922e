#pragma once

// Rules that several options structs of the studies share, in the style of
// common/fields.h Require.

#include <set>
#include <string>
#include <vector>

#include "common/fields.h"

namespace wb {

// False, with "<field> list '<name>' twice" in *why, when a name repeats: two
// cells of the same name would replay into the same folder.
inline bool ListsEachOnce(const std::vector<std::string>& names, const std::string& field, std::string* why) {
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!Require(seen.insert(name).second, field + " list '" + name + "' twice", why)) return false;
  }
  return true;
}

}  // namespace wb
