// The SVG text written by hand, not through an XML library: every value is escaped by
// xml_attribute() below, and the few elements are fixed.
#include "convert/write_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>
#include <vector>

#include "convert/json_format.h"
#include "convert/write_json.h"
#include "document/color.h"

namespace orchid {
namespace {

// `value` as a double-quoted XML attribute value.
std::string xml_attribute(const std::string& name, const std::string& value) {
  std::string out = " " + name + "=\"";
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

// Ids unique in the drawing: the components' own first, then each layer's and
// stroke's, suffixed -2, -3, ... when taken.
class Ids {
 public:
  explicit Ids(const Document& doc) {
    for (const Component& c : doc.components) taken_.insert(c.id);
  }
  std::string fresh(const std::string& wanted) {
    std::string id = wanted;
    for (int n = 2; taken_.count(id); ++n) id = wanted + "-" + std::to_string(n);
    taken_.insert(id);
    return id;
  }

 private:
  std::set<std::string> taken_;
};

const char* layer_label(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Sepal:
      return "sepals";
    case ComponentKind::Petal:
      return "petals";
    case ComponentKind::Labellum:
      return "labellum";
    case ComponentKind::Column:
      return "column";
    case ComponentKind::Cutout:
      break;
  }
  return "cutouts";
}

// A component's strokes with their roles.
std::vector<std::pair<const char*, const Stroke*>> strokes(const Component& c) {
  switch (c.surface) {
    case SurfaceKind::ThreeStroke:
      return {{"axis", &c.axis}, {"left", &c.left}, {"right", &c.right}};
    case SurfaceKind::Profile:
      return {{"profile", &c.profile}};
    case SurfaceKind::Cutout:
    case SurfaceKind::Inflated:
      break;
  }
  return {{"outline", &c.outline}};
}

// The user-space point of canvas point p: (x, -y), 0 not written as -0.
std::string user_point(Vec2 p) { return json_number(p.x) + "," + json_number(0.0 - p.y); }

std::string path_data(const Stroke& s, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    d += (i == 0 ? "M " : i == 1 ? " L " : " ") + user_point(s.points[i]);
  return closed ? d + " Z" : d;
}

// The colour strokes are drawn in: the part's own, darkened to show on white paper, or
// a grey for a part with none.
std::string stroke_colour(const Component& c) {
  if (!c.material.color_given) return "#6b6b6b";
  const Color k = c.material.color;
  return color_to_hex(Color{k.r * 0.25, k.g * 0.25, k.b * 0.25});
}

struct Canvas {
  Vec2 lo, hi, size;  // the drawing and the head with a margin, on the canvas; size = hi - lo
  Vec2 page_cm;       // size in centimetres, for a document in metres
  std::string pen;    // stroke-width, user units
};

// The decimal k / 10^n (n > 0) or k * 10^-n, as the double nearest it.
double decimal(double k, int n) { return n > 0 ? k / std::pow(10.0, n) : k * std::pow(10.0, -n); }

// The drawing's box (and the head) with a margin of 5% of its larger side, rounded out
// to a tenth of that margin's power of ten, so that the page's numbers are short.
Canvas canvas_of(const Document& doc) {
  Box2 box;
  box.add(doc.head);
  for (const Component& k : doc.components)
    for (const auto& [role, s] : strokes(k))
      for (Vec2 p : s->points) box.add(p);
  const double size = std::max(box.size().x, box.size().y);
  const double margin = size > 0 ? 0.05 * size : 1;
  const int n = 1 - static_cast<int>(std::floor(std::log10(margin)));  // the step is 10^-n
  const double step = std::pow(10.0, -n);
  const double x0 = std::floor((box.lo.x - margin) / step), y0 = std::floor((box.lo.y - margin) / step);
  const double x1 = std::ceil((box.hi.x + margin) / step), y1 = std::ceil((box.hi.y + margin) / step);
  Canvas c;
  c.lo = {decimal(x0, n), decimal(y0, n)};
  c.hi = {decimal(x1, n), decimal(y1, n)};
  c.size = {decimal(x1 - x0, n), decimal(y1 - y0, n)};
  c.page_cm = {decimal(x1 - x0, n - 2), decimal(y1 - y0, n - 2)};
  char pen[32];
  std::snprintf(pen, sizeof pen, "%.2g", (size > 0 ? size : 1) / 300);
  c.pen = pen;
  return c;
}

// The root's opening tag: namespaces, page size, viewBox, and the document's own fields.
std::string root_element(const Document& doc, const Canvas& c) {
  const Vec2 size = c.size;
  const bool metres = doc.units == Units::Metres;
  const char* page_unit = metres ? "cm" : units_name(doc.units);
  const Vec2 page = metres ? c.page_cm : size;
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  out += " xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"";
  out += " xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\"";
  out += " version=\"1.1\"";
  out += xml_attribute("width", json_number(page.x) + page_unit);
  out += xml_attribute("height", json_number(page.y) + page_unit);
  out += xml_attribute("viewBox", json_number(c.lo.x) + " " + json_number(0.0 - c.hi.y) + " " + json_number(size.x) +
                                      " " + json_number(size.y));
  out += xml_attribute("data-orchid-units", units_name(doc.units));
  out += xml_attribute("data-orchid-head", json_number(doc.head.x) + " " + json_number(doc.head.y));
  out += xml_attribute("data-orchid-name", doc.name);
  out += ">\n  <sodipodi:namedview id=\"namedview\" pagecolor=\"#ffffff\"";
  return out + xml_attribute("inkscape:document-units", page_unit) + "/>\n";
}

// The component's fields as data-orchid-* attributes, each only where the component
// carries it (kind, layer and snap always, so that no Inkscape layer decides them).
std::string component_attributes(const Component& c) {
  std::string out = xml_attribute("id", c.id) + xml_attribute("data-orchid-kind", kind_name(c.kind)) +
                    xml_attribute("data-orchid-layer", std::to_string(c.layer)) +
                    xml_attribute("data-orchid-snap", c.snap ? "true" : "false");
  if (c.detail) out += xml_attribute("data-orchid-detail", json_number(*c.detail));
  if (c.material.color_given) out += xml_attribute("data-orchid-color", color_to_hex(c.material.color));
  if (c.surface == SurfaceKind::Profile) {
    if (c.ripple_height != 0 || c.ripple_count != 0)
      out += xml_attribute("data-orchid-ripple-height", json_number(c.ripple_height)) +
             xml_attribute("data-orchid-ripple-count", std::to_string(c.ripple_count));
    if (c.depth != Component{}.depth) out += xml_attribute("data-orchid-depth", json_number(c.depth));
  }
  // Single quotes: the JSON's own quotes stay as they are, and it holds no ' < or &.
  if (!c.modifiers.empty()) out += " data-orchid-modifiers='" + modifiers_json(c.modifiers) + "'";
  return out;
}

std::string component_group(const Component& c, const Canvas& canvas, Ids& ids) {
  std::string out = "    <g" + component_attributes(c) + ">\n";
  const std::string colour = stroke_colour(c);
  for (const auto& [role, s] : strokes(c)) {
    const bool closed = std::string(role) == "outline";
    std::string style =
        "fill:none;stroke:" + colour + ";stroke-width:" + canvas.pen + ";stroke-linejoin:round;stroke-linecap:round";
    if (std::string(role) == "axis") style += ";stroke-dasharray:" + canvas.pen + "," + canvas.pen;
    out += "      <path" + xml_attribute("id", ids.fresh(c.id + "-" + role)) +
           xml_attribute("d", path_data(*s, closed)) + xml_attribute("data-orchid-stroke", role) +
           xml_attribute("style", style) + "/>\n";
  }
  return out + "    </g>\n";
}

// Operations as JSON in a CDATA section of <metadata>: Inkscape keeps CDATA as it is
// (plain text it saves with &quot; for every quote, and an element of a namespace of
// our own it warns about), and the reader places its problems in the JSON's text. The
// JSON holds no '>', so no "]]>".
std::string metadata(const Document& doc) {
  if (doc.operations.empty()) return "";
  return "  <metadata id=\"orchid-operations\"><![CDATA[" + write_ops_json(doc.operations) + "]]></metadata>\n";
}

}  // namespace

std::string write_document_svg(const Document& doc) {
  const Canvas canvas = canvas_of(doc);
  Ids ids(doc);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + root_element(doc, canvas) + metadata(doc);
  for (std::size_t i = 0; i < doc.components.size();) {
    const ComponentKind kind = doc.components[i].kind;
    const char* label = layer_label(kind);
    out += "  <g inkscape:groupmode=\"layer\"" + xml_attribute("inkscape:label", label) +
           xml_attribute("id", ids.fresh(std::string("layer-") + label)) + ">\n";
    for (; i < doc.components.size() && doc.components[i].kind == kind; ++i)
      out += component_group(doc.components[i], canvas, ids);
    out += "  </g>\n";
  }
  return out + "</svg>\n";
}

}  // namespace orchid
