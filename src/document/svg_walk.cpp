// The walk: one frame per element on an explicit stack, each holding what the element
// inherits (its transform, visibility, layer and component).
#include "document/svg_walk.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "document/svg_orchid_attributes.h"
#include "document/svg_style.h"
#include "document/svg_transform.h"

namespace orchid {
namespace {

constexpr std::string_view kSvgNs = "http://www.w3.org/2000/svg";
constexpr std::string_view kInkscapeNs = "http://www.inkscape.org/namespaces/inkscape";
constexpr std::size_t kNoPart = SvgElement::kNone;

// The prefixes the root binds to the SVG and Inkscape namespaces ("" for SVG's default).
struct Prefixes {
  std::string svg, inkscape = "inkscape";
  explicit Prefixes(const SvgElement& root) {
    for (const XmlAttribute& a : root.attributes) {
      if (a.name.rfind("xmlns:", 0) != 0) continue;
      if (a.value == kSvgNs) svg = a.name.substr(6);
      if (a.value == kInkscapeNs) inkscape = a.name.substr(6);
    }
  }
  // The SVG local name of `e`, or "" for an element of another namespace.
  std::string local(const SvgElement& e) const {
    const std::size_t colon = e.name.find(':');
    if (colon == std::string::npos) return e.name;
    return e.name.substr(0, colon) == svg ? e.name.substr(colon + 1) : "";
  }
  const XmlAttribute* inkscape_attribute(const SvgElement& e, const std::string& name) const {
    if (const XmlAttribute* a = e.attribute(inkscape + ":" + name)) return a;
    return e.attribute("inkscape:" + name);
  }
};

struct Frame {
  std::size_t element = 0;
  Affine ctm;
  bool visible = true;
  int layer = -1;  // the onion-skin index of the nearest layer, -1 outside any
  std::size_t layer_element = 0;
  std::optional<ComponentKind> layer_kind;
  bool in_kind_layer = false;  // the parent is a layer with a kind
  std::size_t part = kNoPart;
};

class Walker {
 public:
  Walker(const SvgTree& tree, const SvgCanvas& canvas, const ReadLimits& limits, const SvgReport& report,
         SvgWalk& out)
      : tree_(tree), names_(tree.elements[0]), report_(report), out_(out) {
    budget_.units = canvas.units;
    budget_.tolerance = canvas.tolerance;
    budget_.per_stroke = limits.max_stroke_points;
    budget_.remaining = limits.max_drawing_points;
  }

  bool run(const Affine& to_canvas) {
    const SvgElement& root = tree_.elements[0];
    ok_ = check_orchid_attributes(root, SvgPlace::Root, report_, "");
    Frame top;
    top.ctm = to_canvas;
    if (!transformed(root, top)) return false;
    top.visible = svg_visible(root, true);
    push_children(top);
    while (!stack_.empty()) {
      const Frame f = stack_.back();
      stack_.pop_back();
      const std::size_t problems = report_.problems.size(), parts = out_.parts.size();
      visit(f);
      if (report_.problems.size() == problems) continue;
      // A component with a broken stroke is not checked further: its problem is said.
      if (f.part != kNoPart) out_.parts[f.part].broken = true;
      if (out_.parts.size() > parts) out_.parts.back().broken = true;
    }
    return ok_;
  }

 private:
  const SvgElement& element(const Frame& f) const { return tree_.elements[f.element]; }
  std::string part_id(const Frame& f) const {
    if (f.part == kNoPart) return "";
    const XmlAttribute* id = tree_.elements[out_.parts[f.part].element].attribute("id");
    return id ? id->value : "";
  }

  // SVG 1.1 section 5.8.2: a <switch> draws only its first direct child whose conditions
  // hold. No extension is supported, so requiredExtensions fails (as Illustrator's
  // foreignObject wants); requiredFeatures holds (SVG 2 drops it); systemLanguage holds
  // for English, so that the choice does not depend on the machine.
  std::optional<std::size_t> switch_choice(const SvgElement& e) const {
    for (std::size_t child : e.children) {
      const SvgElement& c = tree_.elements[child];
      if (names_.local(c).empty() || c.attribute("requiredExtensions")) continue;
      if (const XmlAttribute* l = c.attribute("systemLanguage"); l && !speaks_english(l->value)) continue;
      return child;
    }
    return std::nullopt;
  }
  static bool speaks_english(std::string_view languages) {
    for (std::size_t at = 0; at <= languages.size();) {
      const std::size_t comma = std::min(languages.find(',', at), languages.size());
      std::string_view tag = languages.substr(at, comma - at);
      while (!tag.empty() && tag.front() == ' ') tag.remove_prefix(1);
      if (tag.size() >= 2 && std::tolower(static_cast<unsigned char>(tag[0])) == 'e' &&
          std::tolower(static_cast<unsigned char>(tag[1])) == 'n' && (tag.size() == 2 || tag[2] == '-' || tag[2] == ' '))
        return true;
      at = comma + 1;
    }
    return false;
  }

  void push_children(const Frame& f) {
    const SvgElement& e = element(f);
    std::vector<std::size_t> chosen;
    if (names_.local(e) == "switch")
      if (auto only = switch_choice(e)) chosen.push_back(*only);
    const auto& kids = names_.local(e) == "switch" ? chosen : e.children;
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
      Frame child = f;
      child.element = *it;
      stack_.push_back(child);
    }
  }

  // The element's transform composed into `f.ctm` (parent then child).
  bool transformed(const SvgElement& e, Frame& f) {
    const XmlAttribute* t = e.attribute("transform");
    if (!t) return true;
    SvgSyntaxError err;
    auto m = parse_svg_transform(t->value, err);
    if (!m) {
      report_.syntax(*t, err, part_id(f));
      return ok_ = false;
    }
    f.ctm = f.ctm * *m;
    return true;
  }

  void visit(Frame f) {
    const SvgElement& e = element(f);
    const std::string name = names_.local(e);
    if (name == "metadata") out_.metadata.push_back(f.element);
    if (name == "use" || name == "svg") {
      report_.at(e.offset, part_id(f),
                 name == "use" ? "<use> is not supported: unlink the clone in Inkscape (Edit > Clone > Unlink Clone) "
                                 "so that the stroke is drawn where it is used"
                               : "a nested <svg> is not supported: draw its strokes in a group of the drawing");
      ok_ = false;
      return;
    }
    const bool container = name == "g" || name == "a" || name == "switch";
    if ((!container && !is_svg_shape(name)) || svg_display_none(e)) return;
    if (!transformed(e, f)) return;
    f.visible = svg_visible(e, f.visible);
    if (container)
      group(e, f);
    else
      shape(e, name, f);
  }

  std::size_t new_part(const Frame& f, ComponentKind kind) {
    SvgPart p;
    p.element = f.element;
    p.kind = kind;
    if (f.layer >= 0) p.layer = f.layer, p.layer_element = f.layer_element;
    out_.parts.push_back(std::move(p));
    return out_.parts.size() - 1;
  }

  // An Inkscape layer (outside components): its onion-skin index and kind into `f`.
  void layer(const SvgElement& e, Frame& f) {
    f.layer = layers_++;
    f.layer_element = f.element;
    if (const XmlAttribute* l = e.attribute("data-orchid-layer")) {
      if (auto index = read_orchid_layer(*l, report_, "")) f.layer = *index; else ok_ = false;
    }
    if (const XmlAttribute* label = names_.inkscape_attribute(e, "label"))
      if (auto kind = layer_label_kind(label->value)) f.layer_kind = kind;
  }

  void group(const SvgElement& e, Frame f) {
    const XmlAttribute* mode = f.part == kNoPart ? names_.inkscape_attribute(e, "groupmode") : nullptr;
    const bool is_layer = mode && mode->value == "layer";
    const XmlAttribute* kind = e.attribute("data-orchid-kind");
    const bool parent_kind_layer = f.in_kind_layer;
    std::optional<ComponentKind> k;
    if (kind) {
      k = read_orchid_kind(*kind, report_);
      if (!k) return void(ok_ = false);
      if (f.part != kNoPart) {
        report_.at(kind->value_offset, part_id(f), "a component inside the component: groups with data-orchid-kind "
                                                   "do not nest");
        return void(ok_ = false);
      }
    }
    if (is_layer) layer(e, f);
    if (!k && f.part == kNoPart && !is_layer && parent_kind_layer) k = f.layer_kind;
    SvgPlace place = is_layer ? SvgPlace::Layer : SvgPlace::Group;
    if (k) {
      f.part = new_part(f, *k);
      out_.parts[f.part].kind_given = kind != nullptr;
      place = SvgPlace::Component;
    }
    ok_ = check_orchid_attributes(e, place, report_, part_id(f)) && ok_;
    f.in_kind_layer = is_layer && f.layer_kind.has_value();
    push_children_marked(f);
  }

  // Children of a kind layer know it (a group there becomes a component).
  void push_children_marked(const Frame& f) {
    const std::size_t before = stack_.size();
    push_children(f);
    for (std::size_t i = before; i < stack_.size(); ++i) stack_[i].in_kind_layer = f.in_kind_layer;
  }

  void shape(const SvgElement& e, const std::string& name, Frame f) {
    const bool lone = f.part == kNoPart;
    const XmlAttribute* own_id = e.attribute("id");
    const std::string component = lone ? (own_id ? own_id->value : "") : part_id(f);
    ok_ = check_orchid_attributes(e, lone ? SvgPlace::LoneShape : SvgPlace::Stroke, report_, component) && ok_;
    if (!f.visible) return;
    SvgStrokeRole role = SvgStrokeRole::None;
    if (const XmlAttribute* r = e.attribute("data-orchid-stroke")) {
      auto parsed = read_orchid_role(*r, report_, component);
      if (!parsed) return void(ok_ = false);
      role = *parsed;
    }
    std::vector<SvgStroke> strokes;
    if (!svg_shape_strokes(e, name, f.ctm, budget_, report_, component, strokes)) return void(ok_ = false);
    if (strokes.empty()) return;
    if (lone) {
      std::optional<ComponentKind> kind = f.in_kind_layer ? f.layer_kind : ComponentKind::Cutout;
      if (const XmlAttribute* k = e.attribute("data-orchid-kind")) kind = read_orchid_kind(*k, report_);
      if (!kind) return void(ok_ = false);
      f.part = new_part(f, *kind);
      out_.parts[f.part].kind_given = true;  // a shape is a component by what it draws
    }
    for (SvgStroke& s : strokes) out_.parts[f.part].strokes.push_back({role, std::move(s), f.element});
  }

  const SvgTree& tree_;
  Prefixes names_;
  const SvgReport& report_;
  SvgWalk& out_;
  SvgShapeBudget budget_;
  std::vector<Frame> stack_;
  int layers_ = 0;
  bool ok_ = true;
};

}  // namespace

std::optional<ComponentKind> layer_label_kind(std::string_view label) {
  std::string l;
  for (char c : label) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "sepal" || l == "sepals") return ComponentKind::Sepal;
  if (l == "petal" || l == "petals") return ComponentKind::Petal;
  if (l == "labellum" || l == "labella" || l == "lip") return ComponentKind::Labellum;
  if (l == "column" || l == "columns") return ComponentKind::Column;
  return std::nullopt;
}

bool walk_svg(const SvgTree& tree, const SvgCanvas& canvas, const ReadLimits& limits, const SvgReport& report,
              SvgWalk& out) {
  Walker w(tree, canvas, limits, report, out);
  return w.run(canvas.to_canvas);
}

}  // namespace orchid
