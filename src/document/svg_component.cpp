// Strokes to a component: roles, surfaces and their rules.
#include "document/svg_component.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "document/component_rules.h"
#include "document/join_outline.h"
#include "document/json_in_svg.h"
#include "document/json_tree.h"
#include "document/read_component.h"
#include "document/svg_orchid_attributes.h"

namespace orchid {
namespace {

const char* role_name(SvgStrokeRole role) {
  switch (role) {
    case SvgStrokeRole::Axis: return "axis";
    case SvgStrokeRole::Left: return "left";
    case SvgStrokeRole::Right: return "right";
    case SvgStrokeRole::Outline: return "outline";
    case SvgStrokeRole::Profile: return "profile";
    case SvgStrokeRole::None: break;
  }
  return "none";
}

class Assembler {
 public:
  Assembler(const SvgPart& part, const SvgTree& tree, const std::string& id, ReadLimits limits,
            const SvgReport& report)
      : part_(part), tree_(tree), report_(report), limits_(limits), max_points_(limits.max_stroke_points) {
    c_.id = id;
    c_.kind = part.kind;
    c_.offset = tree.elements[part.element].offset;
  }

  std::optional<Component> run() {
    if (part_.strokes.empty()) {
      error(c_.offset, "the component has no strokes to be made of (a path or shape inside its group)");
      return std::nullopt;
    }
    if (!roles()) return std::nullopt;
    surfaces();
    fields();
    if (!ok_) return std::nullopt;
    return std::move(c_);
  }

 private:
  void error(std::size_t offset, std::string message) {
    report_.at(offset, c_.id, std::move(message));
    ok_ = false;
  }
  std::size_t at(const SvgPartStroke& s) const { return tree_.elements[s.element].offset; }
  // A stroke for a message: 'ID', or "the <path> at line N" when it has no id; a subpath
  // of a compound path (Inkscape's Path > Combine) as "subpath K of" it.
  std::string name(const SvgPartStroke& s) const {
    const std::size_t k = subpath_number(s);
    return (k ? "subpath " + std::to_string(k) + " of " : std::string()) + element_name(s);
  }
  std::string element_name(const SvgPartStroke& s) const {
    const SvgElement& e = tree_.elements[s.element];
    if (const XmlAttribute* id = e.attribute("id")) return quoted_input(id->value);
    return "the <" + e.name.substr(0, 16) + "> at line " + std::to_string(report_.source.line_column(e.offset).line);
  }
  // The 1-based number of `s` among the subpaths of its element; 0 when it is the only one.
  std::size_t subpath_number(const SvgPartStroke& s) const {
    std::size_t number = 0, count = 0;
    for (const SvgPartStroke& o : part_.strokes)
      if (o.element == s.element && ++count && &o == &s) number = count;
    return count > 1 ? number : 0;
  }
  // Two strokes for a message, which may be subpaths of one compound path.
  std::string two(const SvgPartStroke& a, const SvgPartStroke& b) const {
    if (a.element != b.element) return name(a) + " and " + name(b);
    return "subpaths " + std::to_string(subpath_number(a)) + " and " + std::to_string(subpath_number(b)) + " of " +
           element_name(a) + ", a compound path that Inkscape's Path > Break Apart splits";
  }

  // Every stroke into its role's list; a lone closed stroke with none is the outline.
  bool roles() {
    std::vector<const SvgPartStroke*> unnamed;
    for (const SvgPartStroke& s : part_.strokes)
      (s.role == SvgStrokeRole::None ? unnamed : by_role_[static_cast<int>(s.role)]).push_back(&s);
    const std::string roles = " (give each a data-orchid-stroke: axis, left, right, outline or profile)";
    if (unnamed.size() > 1) {
      error(at(*unnamed[1]), "more than one stroke has no role: " + two(*unnamed[0], *unnamed[1]) +
                                 (unnamed.size() > 2 ? " and " + std::to_string(unnamed.size() - 2) + " more" : "") +
                                 roles);
      return false;
    }
    if (unnamed.size() == 1) {
      if (!unnamed[0]->stroke.closed) {
        error(at(*unnamed[0]), "the open stroke " + name(*unnamed[0]) + " has no role: close it to make the "
                                   "outline, or give it a data-orchid-stroke (axis, left, right, outline or profile)");
        return false;
      }
      auto& outlines = by_role_[static_cast<int>(SvgStrokeRole::Outline)];
      outlines.push_back(unnamed[0]);
      std::sort(outlines.begin(), outlines.end(),  // in document order, for messages
                [](const SvgPartStroke* x, const SvgPartStroke* y) { return x->element < y->element; });
    }
    for (SvgStrokeRole role : {SvgStrokeRole::Axis, SvgStrokeRole::Left, SvgStrokeRole::Right, SvgStrokeRole::Profile}) {
      const auto& list = by_role_[static_cast<int>(role)];
      if (list.size() > 1)
        error(at(*list[1]), std::string("two strokes are the ") + role_name(role) + ": " + two(*list[0], *list[1]));
    }
    return ok_;
  }

  Stroke stroke_of(const SvgPartStroke& s) const {
    Stroke out;
    out.points = s.stroke.points;
    out.point_offsets = s.stroke.offsets;
    out.offset = at(s);
    return out;
  }
  const std::vector<const SvgPartStroke*>& list(SvgStrokeRole role) const { return by_role_[static_cast<int>(role)]; }

  void outline() {
    const auto& pieces = list(SvgStrokeRole::Outline);
    if (pieces.size() == 1) {
      c_.outline = stroke_of(*pieces[0]);
      return;
    }
    for (const SvgPartStroke* p : pieces)
      if (p->stroke.closed)
        return error(at(*pieces[1]), "two outlines in one component: " + two(*pieces[0], *pieces[1]) +
                                         " (an outline in several strokes is made of open ones)");
    std::vector<Stroke> strokes;
    for (const SvgPartStroke* p : pieces) strokes.push_back(stroke_of(*p));
    JoinProblem problem;
    if (!join_outline(strokes, c_.outline, problem)) return error(problem.offset, problem.message);
    if (c_.outline.points.size() > max_points_)
      error(c_.offset, "the outline has " + std::to_string(c_.outline.points.size()) +
                           " points in all its strokes, more than the limit of " + std::to_string(max_points_));
  }

  void three_strokes() {
    const std::string what = "the strokes axis, left and right";
    if (auto problem = three_strokes_kind_problem(what, c_.kind); !problem.empty()) error(c_.offset, problem);
    const std::array<SvgStrokeRole, 3> roles = {SvgStrokeRole::Axis, SvgStrokeRole::Left, SvgStrokeRole::Right};
    const std::array<Stroke*, 3> strokes = {&c_.axis, &c_.left, &c_.right};
    for (int i = 0; i < 3; ++i) {
      const std::string stroke_what = std::string("a stroke with data-orchid-stroke=\"") + role_name(roles[i]) + "\"";
      if (list(roles[i]).empty()) {
        error(c_.offset, three_stroke_missing_problem(stroke_what));
        continue;
      }
      *strokes[i] = stroke_of(*list(roles[i])[0]);
      if (auto problem = three_stroke_points_problem("the " + std::string(role_name(roles[i])) + " stroke " +
                                                         name(*list(roles[i])[0]),
                                                     strokes[i]->points.size());
          !problem.empty())
        error(at(*list(roles[i])[0]), problem);
    }
    c_.surface = SurfaceKind::ThreeStroke;
  }

  void profile() {
    const SvgPartStroke& p = *list(SvgStrokeRole::Profile)[0];
    if (auto problem = profile_kind_problem("a profile stroke", c_.kind); !problem.empty()) error(at(p), problem);
    c_.profile = stroke_of(p);
    if (auto problem = profile_points_problem("the profile " + name(p), c_.profile.points.size()); !problem.empty())
      error(at(p), problem);
    c_.surface = SurfaceKind::Profile;
  }

  void surfaces() {
    const bool outline_given = !list(SvgStrokeRole::Outline).empty(), profile_given = !list(SvgStrokeRole::Profile).empty();
    const bool three = !list(SvgStrokeRole::Axis).empty() || !list(SvgStrokeRole::Left).empty() ||
                       !list(SvgStrokeRole::Right).empty();
    if (outline_given + profile_given + three > 1)
      return error(c_.offset, one_surface_problem("outline", "profile") + " (data-orchid-stroke)");
    if (three) three_strokes();
    if (profile_given) profile();
    if (outline_given) outline();
  }

  void fields() {
    const SvgElement& e = tree_.elements[part_.element];
    c_.layer = default_layer(c_.kind);
    if (part_.layer && !e.attribute("data-orchid-layer")) {
      if (auto problem = layer_problem("the layer's index", *part_.layer); problem.empty())
        c_.layer = *part_.layer;
      else
        error(c_.offset, problem + ": this component's Inkscape layer is number " + std::to_string(*part_.layer) +
                             " in document order; give it (or the component) data-orchid-layer");
    }
    if (!read_orchid_fields(e, report_, c_)) ok_ = false;
    if (const XmlAttribute* m = e.attribute("data-orchid-modifiers")) modifiers(*m);
    if (c_.surface != SurfaceKind::Profile)
      for (const char* name : {"data-orchid-ripple-height", "data-orchid-ripple-count", "data-orchid-depth"})
        if (const XmlAttribute* a = e.attribute(name))
          error(a->name_offset, quoted_input(a->name) + " goes with a labellum's profile stroke");
  }

  // data-orchid-modifiers: the JSON "modifiers" of a three-stroke part, read by the JSON
  // reader's rules and placed in the SVG.
  void modifiers(const XmlAttribute& m) {
    Problems syntax;  // the parser's problems, given the component's name like the reader's
    auto root = parse_json_in_svg(report_.source, m.value_offset, m.file_offset(m.value.size()), syntax);
    for (Problem p : syntax.list()) {
      p.component = c_.id;
      report_.problems.add(std::move(p));
    }
    if (!root) return void(ok_ = false);
    FieldReader r(report_.shared, report_.problems, limits_);
    r.set_component(c_.id);
    const std::size_t before = r.problem_count();
    read_modifiers(r, &*root, c_);
    if (r.problem_count() != before) ok_ = false;
  }

  const SvgPart& part_;
  const SvgTree& tree_;
  const SvgReport& report_;
  ReadLimits limits_;
  std::size_t max_points_;
  Component c_;
  std::array<std::vector<const SvgPartStroke*>, 6> by_role_;
  bool ok_ = true;
};

}  // namespace

std::optional<Component> svg_component(const SvgPart& part, const SvgTree& tree, const std::string& id,
                                       ReadLimits limits, const SvgReport& report) {
  return Assembler(part, tree, id, limits, report).run();
}

}  // namespace orchid
