// Components: their ids, the names of their kinds and the layers the kinds default to.
#include "document/component.h"

#include <algorithm>

#include "document/format_limits.h"

namespace orchid {

bool is_component_id(const std::string& s) {
  return !s.empty() && s.size() <= format::kMaxIdChars && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

const char* kind_name(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Sepal: return "sepal";
    case ComponentKind::Petal: return "petal";
    case ComponentKind::Labellum: return "labellum";
    case ComponentKind::Column: return "column";
    case ComponentKind::Cutout: return "cutout";
  }
  return "cutout";
}

int default_layer(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Sepal: return 0;
    case ComponentKind::Petal: return 1;
    case ComponentKind::Cutout: return 1;
    case ComponentKind::Labellum: return 2;
    case ComponentKind::Column: return 3;
  }
  return 1;
}

}  // namespace orchid
