// The component reader: each surface kind's strokes, then the fields every component
// has. A component is one surface: an "outline", three strokes, or a "profile".
#include "document/read_component.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "base/quote.h"
#include "document/component_rules.h"
#include "document/format_limits.h"
#include "document/join_outline.h"

namespace orchid {
namespace {

void read_id(FieldReader& r, ObjectKeys& keys, const JsonValue& v, Component& c) {
  if (const JsonValue* id = keys.take("id")) {
    if (auto valid = r.component_id(*id, "\"id\"")) {
      c.id = *valid;
      r.set_component(c.id);
    }
  } else {
    r.error(v.offset, "a component needs an \"id\"");
  }
}

// Whether the component has a kind it names rightly.
bool read_kind(FieldReader& r, ObjectKeys& keys, const JsonValue& v, Component& c) {
  const JsonValue* kind = keys.take("kind");
  if (!kind) {
    r.error(v.offset, "a component needs a \"kind\"");
    return false;
  }
  if (!r.expect(*kind, JsonValue::Type::String, "\"kind\"")) return false;
  if (auto k = kind_from_name(kind->string)) {
    c.kind = *k;
    return true;
  }
  r.error(kind->offset, unknown_kind_problem(kind->string));
  return false;
}

// Three strokes (orchid paper 3.3): the axis from base to tip, and the left and right
// edges drawn the same way. Whether the component has any of them.
bool read_three_strokes(FieldReader& r, ObjectKeys& keys, const JsonValue& v, bool kind_ok, Component& c) {
  const char* names[3] = {"axis", "left", "right"};
  const JsonValue* three[3] = {keys.take(names[0]), keys.take(names[1]), keys.take(names[2])};
  if (!three[0] && !three[1] && !three[2]) return false;
  if (kind_ok) {
    if (auto problem = three_strokes_kind_problem("\"axis\", \"left\" and \"right\"", c.kind); !problem.empty())
      r.error(v.offset, problem);
  }
  Stroke* strokes[3] = {&c.axis, &c.left, &c.right};
  for (int i = 0; i < 3; ++i) {
    if (!three[i]) {
      r.error(v.offset, three_stroke_missing_problem(std::string("\"") + names[i] + "\""));
      continue;
    }
    if (auto st = r.stroke(*three[i], names[i])) {
      if (auto problem = three_stroke_points_problem(std::string("\"") + names[i] + "\"", st->points.size());
          !problem.empty())
        r.error(three[i]->offset, problem);
      *strokes[i] = std::move(*st);
    }
  }
  c.surface = SurfaceKind::ThreeStroke;
  return true;
}

// Each point's first number in [lo, hi], or a problem at the point: an across curve's x
// runs from the left edge (-1) to the right (1), an along curve's t from base (0) to tip.
void check_curve_range(FieldReader& r, const Stroke& s, const char* key, const char* what, double lo, double hi) {
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (!(s.points[i].x >= lo && s.points[i].x <= hi)) {
      r.error(s.point_offsets[i], "point " + std::to_string(i) + " of \"" + key + "\" has " + what + " " +
                                      message_number(s.points[i].x) + ", outside " + message_number(lo) + " to " +
                                      message_number(hi));
      return;  // one is enough to say what is wrong
    }
}

// One modifier stroke (orchid paper 3.3, Fig. 2 right): across the part at a fraction
// along its axis, or along it.
Modifier read_modifier(FieldReader& r, const JsonValue& mv) {
  ObjectKeys mk(r, mv, "a modifier", {"across", "curve", "along"});
  Modifier mod;
  mod.offset = mv.offset;
  const JsonValue *across = mk.take("across"), *curve = mk.take("curve"), *along = mk.take("along");
  if (along && !across && !curve) {
    mod.kind = Modifier::Kind::Along;
    if (auto st = r.stroke(*along, "along")) {
      check_curve_range(r, *st, "along", "t", format::kAlongMinT, format::kAlongMaxT);
      mod.curve = st->points;
    }
  } else if (across && curve && !along) {
    mod.kind = Modifier::Kind::Across;
    if (auto f = r.number(*across, "\"across\"")) {
      if (*f > 0 && *f < 1)
        mod.at = *f;
      else
        r.error(across->offset, "\"across\" is a fraction along the axis, between 0 and 1");
    }
    if (auto st = r.stroke(*curve, "curve")) {
      check_curve_range(r, *st, "curve", "x", format::kAcrossMinX, format::kAcrossMaxX);
      mod.curve = st->points;
    }
  } else {
    r.error(mv.offset,
            "a modifier is either {\"across\": t, \"curve\": [[x, dz], ...]} or {\"along\": [[t, dz], ...]}");
  }
  if (!mod.curve.empty() && mod.curve.size() < format::kMinModifierPoints)
    r.error(mv.offset, "a modifier's curve needs at least " + std::to_string(format::kMinModifierPoints) + " points");
  mk.finish();
  return mod;
}

}  // namespace

void read_modifiers(FieldReader& r, const JsonValue* modifiers, Component& c) {
  if (!modifiers) return;
  if (c.surface != SurfaceKind::ThreeStroke) {
    r.error(modifiers->offset, "\"modifiers\" warp three-stroke parts only");
    return;
  }
  if (!r.expect(*modifiers, JsonValue::Type::Array, "\"modifiers\"")) return;
  for (const JsonValue& mv : modifiers->items)
    if (r.expect(mv, JsonValue::Type::Object, "a modifier")) c.modifiers.push_back(read_modifier(r, mv));
}

namespace {

void read_ripple(FieldReader& r, const JsonValue& ripple, Component& c) {
  if (!r.expect(ripple, JsonValue::Type::Object, "\"ripple\"")) return;
  ObjectKeys rk(r, ripple, "a ripple", {"height", "count"});
  if (const JsonValue* h = rk.take("height"))
    if (auto x = r.number(*h, "\"height\"")) {
      if (auto problem = ripple_height_problem("a ripple's \"height\"", *x); problem.empty())
        c.ripple_height = *x;
      else
        r.error(h->offset, problem);
    }
  if (const JsonValue* n = rk.take("count"))
    if (auto x = r.number(*n, "\"count\"")) {
      if (auto problem = ripple_count_problem("a ripple's \"count\"", *x); problem.empty())
        c.ripple_count = static_cast<int>(*x);
      else
        r.error(n->offset, problem);
    }
  rk.finish();
}

// How deep a profile labellum is (DESIGN.md section 3): 1 a pouch, 0 a flat lip.
void read_depth(FieldReader& r, const JsonValue& depth, Component& c) {
  if (auto x = r.number(depth, "\"depth\"")) {
    if (auto problem = depth_problem("a labellum's \"depth\"", *x); problem.empty())
      c.depth = *x;
    else
      r.error(depth.offset, problem);
  }
}

// A labellum from its profile (orchid paper 3.4), with an optional rippled lip. The
// profile's value, or nullptr when the component has none.
const JsonValue* read_profile(FieldReader& r, ObjectKeys& keys, bool kind_ok, Component& c) {
  const JsonValue* profile = keys.take("profile");
  const JsonValue* ripple = keys.take("ripple");
  if (profile) {
    if (kind_ok) {
      if (auto problem = profile_kind_problem("a \"profile\"", c.kind); !problem.empty())
        r.error(profile->offset, problem);
    }
    if (auto st = r.stroke(*profile, "profile")) {
      if (auto problem = profile_points_problem("a \"profile\"", st->points.size()); !problem.empty())
        r.error(profile->offset, problem);
      c.profile = std::move(*st);
    }
    c.surface = SurfaceKind::Profile;
  }
  if (ripple) {
    if (!profile)
      r.error(ripple->offset, "a \"ripple\" goes with a labellum's \"profile\"");
    else
      read_ripple(r, *ripple, c);
  }
  if (const JsonValue* depth = keys.take("depth")) {
    if (!profile)
      r.error(depth->offset, "a \"depth\" goes with a labellum's \"profile\"");
    else
      read_depth(r, *depth, c);
  }
  return profile;
}

// Whether an item of "outline" is a stroke (an array of points) rather than a point:
// an array whose first item is an array.
bool is_stroke_item(const JsonValue& item) {
  return item.type == JsonValue::Type::Array && !item.items.empty() &&
         item.items.front().type == JsonValue::Type::Array;
}

// An outline drawn in several open strokes, [[[x, y], ...], ...] (DESIGN.md section 3),
// joined end to end into one closed stroke.
std::optional<Stroke> read_outline_strokes(FieldReader& r, const JsonValue& outline) {
  std::vector<Stroke> pieces;
  bool ok = true;
  for (std::size_t i = 0; i < outline.items.size(); ++i) {
    const JsonValue& item = outline.items[i];
    if (item.type == JsonValue::Type::Array && !is_stroke_item(item) && !item.items.empty()) {
      r.error(item.offset, "item " + std::to_string(i) + " of \"outline\" is a point, but item 0 is a stroke: " +
                               "an outline is one stroke [[x, y], ...] or a list of strokes [[[x, y], ...], ...]");
      return std::nullopt;
    }
    if (auto st = r.stroke(item, "outline[" + std::to_string(i) + "]"))
      pieces.push_back(std::move(*st));
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  Stroke joined;
  JoinProblem problem;
  if (!join_outline(pieces, joined, problem)) {
    r.error(problem.offset, problem.message);
    return std::nullopt;
  }
  if (joined.points.size() > r.limits().max_stroke_points) {
    r.error(outline.offset, "\"outline\" has " + std::to_string(joined.points.size()) +
                                " points in all its strokes, more than the limit of " +
                                std::to_string(r.limits().max_stroke_points));
    return std::nullopt;
  }
  joined.offset = outline.offset;
  return joined;
}

// An outline as one closed stroke; one whose items are strokes is refused at the first.
std::optional<Stroke> read_outline_stroke(FieldReader& r, const JsonValue& outline) {
  for (std::size_t i = 1; i < outline.items.size(); ++i)
    if (is_stroke_item(outline.items[i])) {
      r.error(outline.items[i].offset,
              "item " + std::to_string(i) + " of \"outline\" is a stroke, but item 0 is a point: " +
                  "an outline is one stroke [[x, y], ...] or a list of strokes [[[x, y], ...], ...]");
      return std::nullopt;
    }
  return r.stroke(outline, "outline");
}

// A paper cutout's (or a column's) outline, when the component has no other surface:
// one closed stroke, or a list of open strokes that join end to end.
void read_outline(FieldReader& r, ObjectKeys& keys, const JsonValue& v, bool kind_ok, Component& c) {
  if (const JsonValue* outline = keys.take("outline")) {
    if (c.surface != SurfaceKind::Cutout) {
      r.error(outline->offset, one_surface_problem("\"outline\"", "\"profile\""));
    } else if (r.expect(*outline, JsonValue::Type::Array, "\"outline\"")) {
      const bool strokes = !outline->items.empty() && is_stroke_item(outline->items.front());
      if (auto s = strokes ? read_outline_strokes(r, *outline) : read_outline_stroke(r, *outline))
        c.outline = std::move(*s);
    }
  } else if (kind_ok && c.surface == SurfaceKind::Cutout) {
    r.error(v.offset,
            "a component needs an \"outline\" (or, for sepals and petals, \"axis\", \"left\" and \"right\"; "
            "for a labellum, a \"profile\")");
  }
}

std::optional<Material> read_material(FieldReader& r, const JsonValue& v) {
  if (!r.expect(v, JsonValue::Type::Object, "\"material\"")) return std::nullopt;
  ObjectKeys keys(r, v, "a material", {"color", "pattern", "texture", "bump"});
  Material m;
  bool ok = true;
  if (const JsonValue* c = keys.take("color")) {
    auto parsed = r.color(*c);
    ok = parsed.has_value();
    if (parsed) m.color = *parsed, m.color_given = true;
  }
  for (const char* later : {"pattern", "texture", "bump"})
    if (const JsonValue* x = keys.take(later)) r.not_yet(x, std::string("a material \"") + later + "\""), ok = false;
  keys.finish();
  return ok ? std::optional<Material>(m) : std::nullopt;
}

// What every component has, whatever its surface: detail, layer, snap and material.
void read_common_fields(FieldReader& r, ObjectKeys& keys, Component& c) {
  if (const JsonValue* detail = keys.take("detail")) {
    c.detail_offset = detail->offset;
    if (auto d = r.number(*detail, "\"detail\"")) {
      if (auto problem = detail_problem("\"detail\"", *d); problem.empty())
        c.detail = *d;
      else
        r.error(detail->offset, problem);
    }
  }
  c.layer = default_layer(c.kind);
  if (const JsonValue* layer = keys.take("layer")) {
    if (auto l = r.number(*layer, "\"layer\"")) {
      if (auto problem = layer_problem("\"layer\"", *l); problem.empty())
        c.layer = static_cast<int>(*l);
      else
        r.error(layer->offset, problem);
    }
  }
  if (const JsonValue* snap = keys.take("snap")) {
    if (r.expect(*snap, JsonValue::Type::Bool, "\"snap\"")) c.snap = snap->boolean;
  }
  if (const JsonValue* m = keys.take("material")) {
    if (auto parsed = read_material(r, *m)) c.material = *parsed;
  }
}

}  // namespace

std::optional<Component> read_component(FieldReader& r, const JsonValue& v, std::size_t index) {
  r.set_component("components[" + std::to_string(index) + "]");
  if (!r.expect(v, JsonValue::Type::Object, "a component")) return std::nullopt;
  ObjectKeys keys(r, v, "a component",
                  {"id", "kind", "outline", "detail", "layer", "snap", "material", "axis", "left", "right", "modifiers",
                   "profile", "ripple", "depth"});
  const std::size_t before = r.problem_count();
  Component c;
  c.offset = v.offset;
  read_id(r, keys, v, c);
  const bool kind_ok = read_kind(r, keys, v, c);
  const bool three_strokes = read_three_strokes(r, keys, v, kind_ok, c);
  read_modifiers(r, keys.take("modifiers"), c);
  if (const JsonValue* profile = read_profile(r, keys, kind_ok, c); profile && three_strokes)
    r.error(profile->offset, "a part is a \"profile\" or three strokes, not both");
  read_outline(r, keys, v, kind_ok, c);
  read_common_fields(r, keys, c);
  keys.finish();
  const bool ok = r.problem_count() == before;
  r.set_component("");
  return ok ? std::optional<Component>(std::move(c)) : std::nullopt;
}

}  // namespace orchid
