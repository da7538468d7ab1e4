#include "scene/quality.h"

namespace orchid {

const char* quality_name(Quality quality) { return quality == Quality::Draft ? "draft" : "final"; }

std::optional<Quality> parse_quality(const std::string& text) {
  if (text == "draft") return Quality::Draft;
  if (text == "final") return Quality::Final;
  return std::nullopt;
}

}  // namespace orchid
