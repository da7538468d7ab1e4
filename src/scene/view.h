// The named views a flower is rendered from (DESIGN.md section 4: front, three-quarter,
// side, top), shared by the camera, the POV-Ray scene and the command line.
#pragma once

#include <optional>
#include <string>

namespace orchid {

enum class View { Front, ThreeQuarter, Side, Top };

const char* view_name(View view);

// "front", "three-quarter", "side", "top"; nullopt for anything else.
std::optional<View> parse_view(const std::string& text);

}  // namespace orchid
