#include "scene/view.h"

namespace orchid {

const char* view_name(View view) {
  switch (view) {
    case View::Front: return "front";
    case View::ThreeQuarter: return "three-quarter";
    case View::Side: return "side";
    case View::Top: return "top";
  }
  return "front";
}

std::optional<View> parse_view(const std::string& text) {
  for (View v : {View::Front, View::ThreeQuarter, View::Side, View::Top})
    if (text == view_name(v)) return v;
  return std::nullopt;
}

}  // namespace orchid
