// The "orchid/1" JSON reader. Unknown keys are errors, not silently ignored
// (DESIGN.md section 3), and so is anything that is not what the format says.
#include "document/read_document.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "document/json_tree.h"

namespace orchid {

std::optional<SourceFile> load_source(const std::string& path, std::size_t max_bytes, Problems& problems) {
  auto problem = [&](ProblemKind kind, std::string message) {
    problems.add({kind, path, 0, 0, "", std::move(message)});
    return std::nullopt;
  };
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return problem(ProblemKind::CannotOpen, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
    std::fclose(f);
    return problem(ProblemKind::CannotOpen, "cannot open: not a regular file");
  }
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    std::fclose(f);
    return problem(ProblemKind::BadInput, "the file is " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                                              std::to_string(max_bytes));
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  const std::size_t got = std::fread(text.data(), 1, text.size(), f);
  const bool failed = std::ferror(f) != 0 || got != text.size();
  std::fclose(f);
  if (failed) return problem(ProblemKind::Io, "read error");
  return SourceFile(path, std::move(text));
}

namespace {

constexpr double kMaxCoordinateMetres = 1000.0;

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool is_hex_color(const std::string& s) {
  return (s.size() == 4 || s.size() == 7) && s[0] == '#' &&
         std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + ("\"" + names[i] + "\"");
  return out;
}

class Reader {
 public:
  Reader(std::shared_ptr<const SourceFile> source, Problems& problems, ReadLimits limits)
      : shared_(std::move(source)), source_(*shared_), problems_(problems), limits_(limits) {}

  std::optional<Document> document(const JsonValue& root);
  std::optional<std::vector<Operation>> ops_file(const JsonValue& root);

 private:
  // The keys of one object: take() each known one, then finish() reports the rest.
  class Keys {
   public:
    Keys(Reader& r, const JsonValue& object, std::string where, std::vector<std::string> known)
        : r_(r), object_(object), where_(std::move(where)), known_(std::move(known)), used_(object.members.size()) {}
    const JsonValue* take(const std::string& key) {
      for (std::size_t i = 0; i < object_.members.size(); ++i)
        if (object_.members[i].key == key) {
          used_[i] = true;
          return &object_.members[i].value;
        }
      return nullptr;
    }
    void finish() {
      for (std::size_t i = 0; i < object_.members.size(); ++i) {
        if (used_[i]) continue;
        const JsonMember& m = object_.members[i];
        std::string message = "unknown key \"" + m.key + "\" in " + where_;
        std::string best;
        std::size_t best_distance = 3;
        for (const std::string& k : known_) {
          const std::size_t d = edit_distance(m.key, k);
          if (d < best_distance) best_distance = d, best = k;
        }
        message += best.empty() ? " (expected one of " + quoted_list(known_) + ")" : " (did you mean \"" + best + "\"?)";
        r_.error(m.key_offset, message);
      }
    }

   private:
    Reader& r_;
    const JsonValue& object_;
    std::string where_;
    std::vector<std::string> known_;
    std::vector<bool> used_;
  };

  void error(std::size_t offset, std::string message) { problems_.at(source_, offset, component_, std::move(message)); }

  bool expect(const JsonValue& v, JsonValue::Type type, const std::string& what) {
    if (v.type == type) return true;
    error(v.offset, what + " must be " + json_type_name(type) + ", not " + json_type_name(v.type));
    return false;
  }

  std::optional<double> number(const JsonValue& v, const std::string& what) {
    if (!expect(v, JsonValue::Type::Number, what)) return std::nullopt;
    if (!std::isfinite(v.number)) {
      error(v.offset, what + " is out of range (not a finite number)");
      return std::nullopt;
    }
    return v.number;
  }

  // A canvas coordinate: finite, and within a kilometre of the origin, which keeps every
  // product in the geometry finite and every position representable in glTF's floats.
  std::optional<double> coordinate(const JsonValue& v, const std::string& what) {
    auto x = number(v, what);
    if (x && std::fabs(*x) * metres_per_unit_ > kMaxCoordinateMetres) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " is %g, too far from the origin (at most %g %s)", *x,
                    kMaxCoordinateMetres / metres_per_unit_, units_name_);
      error(v.offset, what + buf);
      return std::nullopt;
    }
    return x;
  }

  std::optional<Vec2> point(const JsonValue& v, const std::string& what) {
    if (!expect(v, JsonValue::Type::Array, what)) return std::nullopt;
    if (v.items.size() != 2) {
      error(v.offset, what + " must be a point [x, y], not " + std::to_string(v.items.size()) + " numbers");
      return std::nullopt;
    }
    auto x = coordinate(v.items[0], what + " x"), y = coordinate(v.items[1], what + " y");
    if (!x || !y) return std::nullopt;
    return Vec2{*x, *y};
  }

  std::optional<Stroke> stroke(const JsonValue& v, const std::string& what) {
    if (!expect(v, JsonValue::Type::Array, "\"" + what + "\"")) return std::nullopt;
    if (v.items.size() > limits_.max_stroke_points) {
      error(v.offset, "\"" + what + "\" has " + std::to_string(v.items.size()) + " points, more than the limit of " +
                          std::to_string(limits_.max_stroke_points));
      return std::nullopt;
    }
    Stroke s;
    s.offset = v.offset;
    bool ok = true;
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      auto p = point(v.items[i], "point " + std::to_string(i) + " of \"" + what + "\"");
      if (!p) {
        ok = false;
        if (problems_.size() > 50) break;  // one broken stroke should not flood the terminal
        continue;
      }
      s.points.push_back(*p);
      s.point_offsets.push_back(v.items[i].offset);
    }
    if (!ok) return std::nullopt;
    return s;
  }

  std::optional<Color> color(const JsonValue& v) {
    if (!expect(v, JsonValue::Type::String, "\"color\"")) return std::nullopt;
    if (!is_hex_color(v.string)) {
      error(v.offset, "\"color\" must be \"#rrggbb\" or \"#rgb\", not \"" + v.string + "\"");
      return std::nullopt;
    }
    std::string digits = v.string.substr(1);
    if (digits.size() == 3) digits = {digits[0], digits[0], digits[1], digits[1], digits[2], digits[2]};
    // sRGB to linear (IEC 61966-2-1), since glTF and POV-Ray with assumed_gamma 1 want linear colours.
    auto channel = [&](int i) {
      const double c = std::stoi(digits.substr(static_cast<std::size_t>(2 * i), 2), nullptr, 16) / 255.0;
      return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    return Color{channel(0), channel(1), channel(2)};
  }

  void not_yet(const JsonValue* v, const std::string& feature) {
    if (v) error(v->offset, feature + " is not supported by this version of orchidc yet");
  }

  std::optional<Material> material(const JsonValue& v);
  std::optional<Component> component(const JsonValue& v, std::size_t index);
  std::optional<Operation> operation(const JsonValue& v, std::size_t index);
  std::optional<Operation> pose(const JsonMember& m, std::size_t index);
  std::optional<std::string> component_id(const JsonValue& v, const std::string& what);
  std::vector<Operation> operations(const JsonValue& v);

  std::shared_ptr<const SourceFile> shared_;
  const SourceFile& source_;
  Problems& problems_;
  ReadLimits limits_;
  std::string component_;  // the id of the component being read, for messages
  double metres_per_unit_ = 0.001;
  const char* units_name_ = "mm";
};

std::optional<Material> Reader::material(const JsonValue& v) {
  if (!expect(v, JsonValue::Type::Object, "\"material\"")) return std::nullopt;
  Keys keys(*this, v, "a material", {"color", "pattern", "texture", "bump"});
  Material m;
  bool ok = true;
  if (const JsonValue* c = keys.take("color")) {
    auto parsed = color(*c);
    ok = parsed.has_value();
    if (parsed) m.color = *parsed, m.color_given = true;
  }
  for (const char* later : {"pattern", "texture", "bump"})
    if (const JsonValue* x = keys.take(later)) not_yet(x, std::string("a material \"") + later + "\""), ok = false;
  keys.finish();
  return ok ? std::optional<Material>(m) : std::nullopt;
}

std::optional<Component> Reader::component(const JsonValue& v, std::size_t index) {
  component_ = "components[" + std::to_string(index) + "]";
  if (!expect(v, JsonValue::Type::Object, "a component")) return std::nullopt;
  Keys keys(*this, v, "a component",
            {"id", "kind", "outline", "detail", "layer", "snap", "material", "axis", "left", "right", "modifiers",
             "profile", "ripple"});
  const std::size_t before = problems_.size();
  Component c;
  c.offset = v.offset;

  if (const JsonValue* id = keys.take("id")) {
    if (expect(*id, JsonValue::Type::String, "\"id\"")) {
      if (is_component_id(id->string)) {
        c.id = id->string;
        component_ = c.id;
      } else {
        error(id->offset, "\"id\" must be 1 to 64 letters, digits, '_' or '-', not \"" + id->string + "\"");
      }
    }
  } else {
    error(v.offset, "a component needs an \"id\"");
  }

  bool kind_ok = false;
  if (const JsonValue* kind = keys.take("kind")) {
    if (expect(*kind, JsonValue::Type::String, "\"kind\"")) {
      const std::vector<std::pair<std::string, ComponentKind>> kinds = {{"sepal", ComponentKind::Sepal},
                                                                        {"petal", ComponentKind::Petal},
                                                                        {"labellum", ComponentKind::Labellum},
                                                                        {"column", ComponentKind::Column},
                                                                        {"cutout", ComponentKind::Cutout}};
      for (const auto& [name, k] : kinds)
        if (kind->string == name) c.kind = k, kind_ok = true;
      if (!kind_ok)
        error(kind->offset, "unknown kind \"" + kind->string +
                                "\" (expected \"sepal\", \"petal\", \"labellum\", \"column\" or \"cutout\")");
    }
  } else {
    error(v.offset, "a component needs a \"kind\"");
  }

  // Three strokes (orchid paper 3.3): the axis from base to tip, and the left and right
  // edges drawn the same way.
  const JsonValue* three[3] = {keys.take("axis"), keys.take("left"), keys.take("right")};
  const JsonValue* modifiers = keys.take("modifiers");
  if (three[0] || three[1] || three[2]) {
    if (kind_ok && c.kind != ComponentKind::Sepal && c.kind != ComponentKind::Petal)
      error(v.offset, "\"axis\", \"left\" and \"right\" make sepals and petals, not a " + std::string(kind_name(c.kind)));
    const char* names[3] = {"axis", "left", "right"};
    Stroke* strokes[3] = {&c.axis, &c.left, &c.right};
    for (int i = 0; i < 3; ++i) {
      if (!three[i]) {
        error(v.offset, std::string("a three-stroke part needs \"") + names[i] + "\" too");
        continue;
      }
      if (auto st = stroke(*three[i], names[i])) {
        if (st->points.size() < 2) error(three[i]->offset, std::string("\"") + names[i] + "\" needs at least 2 points");
        *strokes[i] = std::move(*st);
      }
    }
    c.surface = SurfaceKind::ThreeStroke;
  }
  if (modifiers) {
    if (c.surface != SurfaceKind::ThreeStroke) error(modifiers->offset, "\"modifiers\" warp three-stroke parts only");
    else if (expect(*modifiers, JsonValue::Type::Array, "\"modifiers\""))
      for (const JsonValue& mv : modifiers->items) {
        if (!expect(mv, JsonValue::Type::Object, "a modifier")) continue;
        Keys mk(*this, mv, "a modifier", {"across", "curve", "along"});
        Modifier mod;
        mod.offset = mv.offset;
        const JsonValue *across = mk.take("across"), *curve = mk.take("curve"), *along = mk.take("along");
        if (along && !across && !curve) {
          mod.kind = Modifier::Kind::Along;
          if (auto st = stroke(*along, "along")) mod.curve = st->points;
        } else if (across && curve && !along) {
          mod.kind = Modifier::Kind::Across;
          if (auto f = number(*across, "\"across\"")) {
            if (*f > 0 && *f < 1) mod.at = *f;
            else error(across->offset, "\"across\" is a fraction along the axis, between 0 and 1");
          }
          if (auto st = stroke(*curve, "curve")) mod.curve = st->points;
        } else {
          error(mv.offset, "a modifier is either {\"across\": t, \"curve\": [[x, dz], ...]} or {\"along\": [[t, dz], ...]}");
        }
        if (!mod.curve.empty() && mod.curve.size() < 2) error(mv.offset, "a modifier's curve needs at least 2 points");
        mk.finish();
        c.modifiers.push_back(std::move(mod));
      }
  }
  // A labellum from its profile (orchid paper 3.4), with an optional rippled lip.
  const JsonValue* profile = keys.take("profile");
  const JsonValue* ripple = keys.take("ripple");
  if (profile) {
    if (kind_ok && c.kind != ComponentKind::Labellum) error(profile->offset, "a \"profile\" makes a labellum only");
    if (auto st = stroke(*profile, "profile")) {
      if (st->points.size() < 3) error(profile->offset, "a \"profile\" needs at least 3 points");
      c.profile = std::move(*st);
    }
    c.surface = SurfaceKind::Profile;
  }
  if (ripple) {
    if (!profile) {
      error(ripple->offset, "a \"ripple\" goes with a labellum's \"profile\"");
    } else if (expect(*ripple, JsonValue::Type::Object, "\"ripple\"")) {
      Keys rk(*this, *ripple, "a ripple", {"height", "count"});
      if (const JsonValue* h = rk.take("height"))
        if (auto x = number(*h, "\"height\"")) {
          if (*x >= 0) c.ripple_height = *x;
          else error(h->offset, "a ripple's \"height\" is not negative");
        }
      if (const JsonValue* n = rk.take("count"))
        if (auto x = number(*n, "\"count\"")) {
          if (std::floor(*x) == *x && *x >= 0 && *x <= 64) c.ripple_count = static_cast<int>(*x);
          else error(n->offset, "a ripple's \"count\" is a whole number from 0 to 64");
        }
      rk.finish();
    }
  }

  if (profile && c.surface == SurfaceKind::Profile && (three[0] || three[1] || three[2]))
    error(profile->offset, "a part is a \"profile\" or three strokes, not both");
  if (const JsonValue* outline = keys.take("outline")) {
    if (c.surface != SurfaceKind::Cutout) error(outline->offset, "a part is an \"outline\", a \"profile\" or three strokes: one of them");
    else if (auto s = stroke(*outline, "outline")) c.outline = std::move(*s);
  } else if (kind_ok && c.surface == SurfaceKind::Cutout) {
    error(v.offset, "a component needs an \"outline\" (or, for sepals and petals, \"axis\", \"left\" and \"right\"; "
                    "for a labellum, a \"profile\")");
  }

  if (const JsonValue* detail = keys.take("detail")) {
    c.detail_offset = detail->offset;
    if (auto d = number(*detail, "\"detail\"")) {
      if (*d > 0)
        c.detail = *d;
      else
        error(detail->offset, "\"detail\" must be a positive spacing in document units");
    }
  }

  c.layer = default_layer(c.kind);
  if (const JsonValue* layer = keys.take("layer")) {
    if (auto l = number(*layer, "\"layer\"")) {
      if (std::floor(*l) == *l && *l >= 0 && *l <= 15)  // 1.0 is a whole number, as in JSON Schema
        c.layer = static_cast<int>(*l);
      else
        error(layer->offset, "\"layer\" must be a whole number from 0 (back) to 15 (front)");
    }
  }

  if (const JsonValue* snap = keys.take("snap")) {
    if (expect(*snap, JsonValue::Type::Bool, "\"snap\"")) c.snap = snap->boolean;
  }

  if (const JsonValue* m = keys.take("material")) {
    if (auto parsed = material(*m)) c.material = *parsed;
  }

  keys.finish();
  const bool ok = problems_.size() == before;
  component_.clear();
  return ok ? std::optional<Component>(std::move(c)) : std::nullopt;
}

std::optional<Operation> Reader::operation(const JsonValue& v, std::size_t index) {
  component_.clear();
  if (!expect(v, JsonValue::Type::Object, "an operation")) return std::nullopt;
  if (v.members.size() != 1) {
    error(v.offset, "an operation is an object with one key: \"fold\", \"crease\", \"rotate\", \"mirror\" or \"arrange\"");
    return std::nullopt;
  }
  const JsonMember& m = v.members[0];
  const std::size_t before = problems_.size();
  Operation op;
  op.source = shared_;
  op.offset = v.offset;
  const char* expected = "(expected \"fold\", \"crease\", \"rotate\", \"mirror\" or \"arrange\")";
  if (m.key == "rotate" || m.key == "mirror" || m.key == "arrange") return pose(m, index);
  if (m.key != "fold" && m.key != "crease") {
    error(m.key_offset, "unknown operation \"" + m.key + "\" " + expected);
    return std::nullopt;
  }
  const bool is_fold = m.key == "fold";
  const JsonValue& body = m.value;
  if (!expect(body, JsonValue::Type::Object, "\"" + m.key + "\"")) return std::nullopt;
  Keys keys(*this, body, "a " + m.key,
            is_fold ? std::vector<std::string>{"component", "at", "angle", "drag", "arc", "rigidity", "law"}
                    : std::vector<std::string>{"component", "line", "side", "angle"});
  if (const JsonValue* c = keys.take("component")) {
    if (expect(*c, JsonValue::Type::String, "\"component\"")) op.component = c->string, op.component_offset = c->offset;
  } else {
    error(body.offset, "operation " + std::to_string(index) + " needs the \"component\" it applies to");
  }
  component_ = op.component;
  auto fraction = [&](const char* key, double& out) {
    if (const JsonValue* x = keys.take(key))
      if (auto f = number(*x, std::string("\"") + key + "\"")) {
        if (*f >= 0 && *f <= 1) out = *f;
        else error(x->offset, std::string("\"") + key + "\" must be from 0 to 1");
      }
  };
  std::optional<double> angle;
  if (const JsonValue* a = keys.take("angle")) {
    if (auto deg = number(*a, "\"angle\"")) {
      if (std::fabs(*deg) <= 360) angle = *deg;
      else error(a->offset, "\"angle\" must be between -360 and 360 degrees");
    }
  }
  if (is_fold) {
    FoldOp fold;
    fold.angle = angle;
    if (const JsonValue* at = keys.take("at")) {
      fold.at_offset = at->offset;
      if (auto p = point(*at, "\"at\"")) fold.at = *p;
    } else {
      error(body.offset, "a fold needs \"at\", the point to pick the foldable area by");
    }
    if (const JsonValue* d = keys.take("drag")) {
      fold.drag_offset = d->offset;
      if (auto p = point(*d, "\"drag\"")) fold.drag = *p;
    }
    if (fold.angle.has_value() == fold.drag.has_value() && problems_.size() == before)
      error(body.offset, "a fold needs either \"angle\" or \"drag\" (not both)");
    fraction("arc", fold.arc);
    fraction("rigidity", fold.rigidity);
    if (const JsonValue* law = keys.take("law")) {
      if (expect(*law, JsonValue::Type::String, "\"law\"")) {
        if (law->string == "linear") fold.law = FoldLaw::Linear;
        else if (law->string == "isometric") fold.law = FoldLaw::Isometric;
        else error(law->offset, "\"law\" must be \"linear\" or \"isometric\", not \"" + law->string + "\"");
      }
    }
    op.action = std::move(fold);
  } else {
    CreaseOp crease;
    if (const JsonValue* line = keys.take("line")) {
      crease.line_offset = line->offset;
      if (auto s = stroke(*line, "line")) {
        crease.line = s->points;
        if (crease.line.size() > 2) error(line->offset, "a curved crease (a \"line\" of more than 2 points) is not supported by this version of orchidc yet");
        else if (crease.line.size() < 2 || crease.line[0] == crease.line[1]) error(line->offset, "a crease \"line\" needs 2 distinct points");
      }
    } else {
      error(body.offset, "a crease needs a \"line\"");
    }
    if (const JsonValue* side = keys.take("side")) {
      crease.side_offset = side->offset;
      if (auto p = point(*side, "\"side\"")) crease.side = *p;
    } else {
      error(body.offset, "a crease needs a \"side\", a point on the part to lift");
    }
    if (!angle && problems_.size() == before) error(body.offset, "a crease needs an \"angle\"");
    crease.angle = angle.value_or(0);
    op.action = std::move(crease);
  }
  keys.finish();
  component_.clear();
  if (problems_.size() != before) return std::nullopt;
  return op;
}

std::optional<std::string> Reader::component_id(const JsonValue& v, const std::string& what) {
  if (!expect(v, JsonValue::Type::String, what)) return std::nullopt;
  if (!is_component_id(v.string)) {
    error(v.offset, what + " must be 1 to 64 letters, digits, '_' or '-', not \"" + v.string + "\"");
    return std::nullopt;
  }
  return v.string;
}

// rotate, mirror and arrange: poses about the head (sculpture paper section 8.3).
std::optional<Operation> Reader::pose(const JsonMember& m, std::size_t index) {
  const std::size_t before = problems_.size();
  Operation op;
  op.source = shared_;
  op.offset = m.key_offset;
  const bool is_rotate = m.key == "rotate", is_mirror = m.key == "mirror", is_arrange = !is_rotate && !is_mirror;
  const JsonValue& body = m.value;
  if (!expect(body, JsonValue::Type::Object, "\"" + m.key + "\"")) return std::nullopt;
  const std::vector<std::string> allowed =
      is_rotate   ? std::vector<std::string>{"component", "yaw", "pitch", "trackball"}
      : is_mirror ? std::vector<std::string>{"component", "as"}
                  : std::vector<std::string>{"sepal", "petal", "sepals", "petals"};
  Keys keys(*this, body, (is_arrange ? "an " : "a ") + m.key, allowed);
  const char* subject = is_arrange ? "sepal" : "component";
  if (const JsonValue* c = keys.take(subject)) {
    if (auto id = component_id(*c, std::string("\"") + subject + "\"")) op.component = *id, op.component_offset = c->offset;
  } else {
    error(body.offset, "operation " + std::to_string(index) + " needs the \"" + subject + "\" it applies to");
  }
  component_ = op.component;
  auto degrees = [&](const char* key, double& out, double lo, double hi) {
    const JsonValue* x = keys.take(key);
    if (!x) return false;
    if (auto deg = number(*x, std::string("\"") + key + "\"")) {
      if (*deg >= lo && *deg <= hi) out = *deg;
      else error(x->offset, std::string("\"") + key + "\" must be from " + message_number(lo) + " to " + message_number(hi) + " degrees");
    }
    return true;
  };
  if (is_rotate) {
    RotateOp rotate;
    const bool yaw = degrees("yaw", rotate.yaw, -360, 360), pitch = degrees("pitch", rotate.pitch, -360, 360);
    if (const JsonValue* t = keys.take("trackball")) {
      if (yaw || pitch) error(t->offset, "a rotate is either \"yaw\" and \"pitch\" or a \"trackball\", not both");
      if (expect(*t, JsonValue::Type::Object, "\"trackball\"")) {
        Keys tk(*this, *t, "a trackball", {"from", "to"});
        std::optional<Vec2> ends[2];
        const char* names[2] = {"from", "to"};
        for (int i = 0; i < 2; ++i) {
          if (const JsonValue* p = tk.take(names[i])) ends[i] = point(*p, std::string("\"") + names[i] + "\"");
          else error(t->offset, std::string("a trackball needs \"") + names[i] + "\", a point on the canvas");
        }
        tk.finish();
        if (ends[0] && ends[1]) rotate.trackball = std::array<Vec2, 2>{*ends[0], *ends[1]};
      }
    } else if (!yaw && !pitch) {
      error(body.offset, "a rotate needs \"yaw\", \"pitch\" (degrees) or a \"trackball\" drag");
    }
    op.action = std::move(rotate);
  } else if (is_mirror) {
    MirrorOp mirror;
    if (const JsonValue* as = keys.take("as")) {
      mirror.as_offset = as->offset;
      if (auto id = component_id(*as, "\"as\"")) mirror.as = *id;
    } else {
      error(body.offset, "a mirror needs \"as\", the id of the mirrored copy");
    }
    op.action = std::move(mirror);
  } else {
    ArrangeOp arrange;
    if (const JsonValue* p = keys.take("petal")) {
      if (auto id = component_id(*p, "\"petal\"")) arrange.petal = *id, arrange.petal_offset = p->offset;
    } else {
      error(body.offset, "an arrange needs the \"petal\" to place beside the sepals");
    }
    degrees("sepals", arrange.sepal_angle, 0, 180);
    degrees("petals", arrange.petal_angle, 0, 180);
    op.action = std::move(arrange);
  }
  keys.finish();
  component_.clear();
  if (problems_.size() != before) return std::nullopt;
  return op;
}

std::vector<Operation> Reader::operations(const JsonValue& v) {
  std::vector<Operation> out;
  if (!expect(v, JsonValue::Type::Array, "\"operations\"")) return out;
  for (std::size_t i = 0; i < v.items.size(); ++i)
    if (auto op = operation(v.items[i], i)) out.push_back(std::move(*op));
  return out;
}

std::optional<std::vector<Operation>> Reader::ops_file(const JsonValue& root) {
  if (!expect(root, JsonValue::Type::Object, "an operations file")) return std::nullopt;
  Keys keys(*this, root, "an operations file", {"format", "operations"});
  const std::size_t before = problems_.size();
  const JsonValue* format = keys.take("format");
  if (!format) error(root.offset, "an operations file needs \"format\": \"orchid-ops/1\"");
  else if (expect(*format, JsonValue::Type::String, "\"format\"") && format->string != "orchid-ops/1")
    error(format->offset, "unsupported format \"" + format->string + "\" (an operations file is \"orchid-ops/1\")");
  std::vector<Operation> ops;
  if (const JsonValue* list = keys.take("operations")) ops = operations(*list);
  else error(root.offset, "an operations file needs \"operations\"");
  keys.finish();
  if (problems_.size() != before) return std::nullopt;
  return ops;
}

std::optional<Document> Reader::document(const JsonValue& root) {
  if (!expect(root, JsonValue::Type::Object, "an orchid document")) return std::nullopt;
  Keys keys(*this, root, "the document", {"format", "name", "units", "head", "components", "operations"});
  const std::size_t before = problems_.size();
  Document doc;

  const JsonValue* format = keys.take("format");
  if (!format) {
    error(root.offset, "the document needs \"format\": \"orchid/1\"");
  } else if (expect(*format, JsonValue::Type::String, "\"format\"") && format->string != "orchid/1") {
    error(format->offset, "unsupported format \"" + format->string + "\" (this version reads \"orchid/1\")");
  }

  if (const JsonValue* name = keys.take("name")) {
    if (expect(*name, JsonValue::Type::String, "\"name\"")) {
      const bool control = std::any_of(name->string.begin(), name->string.end(),
                                       [](char ch) { return static_cast<unsigned char>(ch) < 0x20; });
      if (name->string.empty() || name->string.size() > 128 || control)
        error(name->offset, "\"name\" must be 1 to 128 characters with no control characters");
      else
        doc.name = name->string;
    }
  }
  if (doc.name.empty()) {
    // The file's stem, as a name for the glTF root node.
    std::string stem = source_.path().substr(source_.path().find_last_of('/') + 1);
    stem = stem.substr(0, stem.find('.'));
    doc.name = stem.empty() ? "orchid" : stem;
  }

  if (const JsonValue* units = keys.take("units")) {
    if (expect(*units, JsonValue::Type::String, "\"units\"")) {
      const std::vector<std::pair<std::string, Units>> names = {
          {"mm", Units::Millimetres}, {"cm", Units::Centimetres}, {"m", Units::Metres}, {"px", Units::Pixels}};
      bool found = false;
      for (const auto& [n, u] : names)
        if (units->string == n) doc.units = u, found = true;
      metres_per_unit_ = metres_per_unit(doc.units);
      units_name_ = orchid::units_name(doc.units);
      if (!found) error(units->offset, "unknown units \"" + units->string + "\" (expected \"mm\", \"cm\", \"m\" or \"px\")");
    }
  }

  if (const JsonValue* head = keys.take("head")) {
    if (auto p = point(*head, "\"head\"")) doc.head = *p;
  }

  if (const JsonValue* components = keys.take("components")) {
    if (expect(*components, JsonValue::Type::Array, "\"components\"")) {
      if (components->items.empty()) error(components->offset, "\"components\" is empty: there is nothing to build");
      if (components->items.size() > limits_.max_components)
        error(components->offset, "there are " + std::to_string(components->items.size()) +
                                      " components, more than the limit of " + std::to_string(limits_.max_components));
      else
        for (std::size_t i = 0; i < components->items.size(); ++i) {
          auto c = component(components->items[i], i);
          if (!c) continue;
          for (const Component& other : doc.components)
            if (other.id == c->id) {
              const auto first = source_.line_column(other.offset);
              component_ = c->id;
              error(components->items[i].offset, "duplicate id \"" + c->id + "\" (first used at line " +
                                                     std::to_string(first.line) + ")");
              component_.clear();
            }
          doc.components.push_back(std::move(*c));
        }
    }
  } else {
    error(root.offset, "the document needs \"components\"");
  }

  if (const JsonValue* list = keys.take("operations")) doc.operations = operations(*list);

  keys.finish();
  if (problems_.size() != before) return std::nullopt;
  return doc;
}

}  // namespace

std::optional<Document> read_document(const SourceFile& source, Problems& problems, ReadLimits limits) {
  auto root = parse_json(source, problems);
  if (!root) return std::nullopt;
  auto shared = std::make_shared<const SourceFile>(source);
  auto doc = Reader(shared, problems, limits).document(*root);
  if (doc) doc->source = shared;
  return doc;
}

std::optional<std::vector<Operation>> read_ops_file(const std::string& path, Problems& problems, ReadLimits limits) {
  auto source = load_source(path, limits.max_file_bytes, problems);
  if (!source) return std::nullopt;
  auto root = parse_json(*source, problems);
  if (!root) return std::nullopt;
  return Reader(std::make_shared<const SourceFile>(std::move(*source)), problems, limits).ops_file(*root);
}

std::optional<Document> read_document_file(const std::string& path, Problems& problems, ReadLimits limits) {
  auto source = load_source(path, limits.max_file_bytes, problems);
  if (!source) return std::nullopt;
  return read_document(*source, problems, limits);
}

}  // namespace orchid
