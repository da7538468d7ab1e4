#include "export/analysis_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "geometry/polyline.h"

namespace orchid {
namespace {

double rounded(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // never -0
}

nlohmann::json point(Vec2 p) { return nlohmann::json::array({rounded(p.x), rounded(p.y)}); }

// The hinge polyline of axis `i` of the part's fold sites when it is a curved crease's
// (the creases' axes follow the analysis's); empty for a straight axis.
std::vector<Vec2> curved_hinge(const Part& part, std::size_t i) {
  if (i < part.analysis.axes.size()) return {};
  const Crease& crease = part.creases.at(i - part.analysis.axes.size());
  return is_curved(crease) ? crease_hinge(crease) : std::vector<Vec2>{};
}

nlohmann::ordered_json class_counts(const FoldAnalysis& a, bool after) {
  std::size_t t = 0, s = 0, j = 0;
  for (std::size_t i = 0; i < a.classes.size(); ++i) {
    if (after && a.pruned[i]) continue;
    switch (after ? a.reclassified[i] : a.classes[i]) {
      case TriangleClass::Terminal: ++t; break;
      case TriangleClass::Sleeve: ++s; break;
      case TriangleClass::Junction: ++j; break;
    }
  }
  nlohmann::ordered_json counts;  // the order of DESIGN.md's example
  counts["terminal"] = t;
  counts["sleeve"] = s;
  counts["junction"] = j;
  return counts;
}

}  // namespace

std::string write_analysis_json(const Flower& flower) {
  nlohmann::ordered_json doc;
  doc["format"] = "orchid-analysis/1";
  doc["units"] = units_name(flower.units);
  doc["components"] = nlohmann::ordered_json::array();
  for (const Part& part : flower.parts) {
    const FoldAnalysis& a = part.analysis;
    const FoldSites sites = fold_sites(part);  // the analysis's axes and areas, then the creases'
    nlohmann::ordered_json c;
    c["id"] = part.id;
    c["surface"] = part.surface == SurfaceKind::ThreeStroke ? "three-stroke"
                   : part.surface == SurfaceKind::Profile   ? "profile"
                   : part.surface == SurfaceKind::Inflated  ? "inflated"
                                                            : "cutout";
    c["outline_points"] = a.mesh.vertices.size();
    c["triangles"] = class_counts(a, false);
    c["pruned"] = class_counts(a, true);
    c["fold_axes"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < sites.axes.size(); ++i) {
      nlohmann::ordered_json axis;
      axis["id"] = i;
      axis["from"] = point(sites.axes[i].from);
      axis["to"] = point(sites.axes[i].to);
      const std::vector<Vec2> hinge = curved_hinge(part, i);  // a curved crease: its polyline too
      if (!hinge.empty()) {
        axis["line"] = nlohmann::ordered_json::array();
        for (Vec2 p : hinge) axis["line"].push_back(nlohmann::ordered_json(point(p)));
      }
      axis["kind"] = axis_kind_name(sites.axes[i].kind);
      c["fold_axes"].push_back(axis);
    }
    c["foldable_areas"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < sites.areas.size(); ++i) {
      const FoldableArea& fa = sites.areas[i];
      nlohmann::ordered_json area;
      area["id"] = i;
      area["axis"] = fa.axis;
      area["parent"] = fa.parent < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(fa.parent);
      area["area"] = rounded(fa.area);
      area["triangles"] = fa.triangles;
      c["foldable_areas"].push_back(area);
    }
    // What each fold or crease did, and the worst edge stretch that fold alone gives the
    // sheet under each law (section 9: Eq. 1 stretches beyond 90 degrees).
    c["folds"] = nlohmann::ordered_json::array();
    for (const FoldRecord& f : part.folds) {
      nlohmann::ordered_json fold;
      fold["operation"] = f.operation;
      fold["kind"] = f.crease ? "crease" : "fold";
      fold["area"] = f.area;
      fold["angle"] = rounded(f.angle_degrees);
      fold["stretch"] = {{"linear", rounded(f.stretch_linear)}, {"isometric", rounded(f.stretch_isometric)}};
      c["folds"].push_back(fold);
    }
    c["mesh"] = {{"vertices", part.mesh.positions.size()}, {"triangles", part.mesh.triangles.size()}};
    doc["components"].push_back(c);
  }
  return doc.dump(2) + "\n";
}

namespace {

class Svg {
 public:
  Svg& text(const std::string& s) {
    out_ += s;
    return *this;
  }
  Svg& num(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", x == 0 ? 0.0 : x);
    out_ += b;
    return *this;
  }
  // Canvas y runs up, SVG's down.
  Svg& xy(Vec2 p) { return num(p.x).text(",").num(-p.y); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* class_colour(TriangleClass c) {
  switch (c) {
    case TriangleClass::Terminal: return "#e8a33d";
    case TriangleClass::Sleeve: return "#8cc5a0";
    case TriangleClass::Junction: return "#6c8ed8";
  }
  return "#cccccc";
}

}  // namespace

std::string write_analysis_svg(const Flower& flower) {
  Box2 box;
  for (const Part& part : flower.parts)
    for (Vec2 p : part.analysis.mesh.vertices) box.add(p);
  if (box.empty()) box.add({0, 0});
  const double size = std::max({box.size().x, box.size().y, 1e-9});
  const double margin = 0.06 * size, line = size / 400;
  Svg s;
  s.text("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  s.text("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"")
      .num(1000 * (box.size().y + 2 * margin) / (box.size().x + 2 * margin)).text("\" viewBox=\"")
      .num(box.lo.x - margin).text(" ").num(-box.hi.y - margin).text(" ").num(box.size().x + 2 * margin).text(" ")
      .num(box.size().y + 2 * margin).text("\">\n");
  s.text("<title>").text(escape(flower.name)).text(": fold analysis</title>\n");
  s.text("<rect x=\"").num(box.lo.x - margin).text("\" y=\"").num(-box.hi.y - margin).text("\" width=\"")
      .num(box.size().x + 2 * margin).text("\" height=\"").num(box.size().y + 2 * margin).text("\" fill=\"#ffffff\"/>\n");
  for (const Part& part : flower.parts) {
    const FoldAnalysis& a = part.analysis;
    const FoldSites sites = fold_sites(part);  // numbered as in the analysis JSON
    s.text("<g id=\"").text(escape(part.id)).text("\">\n");
    // Triangles by class; pruned ones faded, in their class before pruning.
    for (std::size_t t = 0; t < a.mesh.triangles.size(); ++t) {
      const Triangle& tri = a.mesh.triangles[t];
      const bool pruned = a.pruned[t];
      s.text("<polygon points=\"").xy(a.mesh.vertices[tri[0]]).text(" ").xy(a.mesh.vertices[tri[1]]).text(" ")
          .xy(a.mesh.vertices[tri[2]]).text("\" fill=\"")
          .text(class_colour(pruned ? a.classes[t] : a.reclassified[t])).text("\" fill-opacity=\"")
          .text(pruned ? "0.22" : "0.85").text("\" stroke=\"#ffffff\" stroke-width=\"").num(line * 0.6).text("\"/>\n");
    }
    // Foldable areas, outlined dashed: the smaller side of each axis (the larger is the
    // rest of the part, and outlining it too would hide the outline).
    const std::vector<FoldableArea>& areas = sites.areas;
    for (std::size_t i = 0; i < areas.size(); ++i) {
      const FoldableArea& area = areas[i];
      const bool pair = i + 1 < areas.size() && areas[i + 1].axis == area.axis;
      const bool pair_before = i > 0 && areas[i - 1].axis == area.axis;
      if ((pair && areas[i + 1].area < area.area) || (pair_before && areas[i - 1].area <= area.area)) continue;
      const std::vector<Vec2> perimeter = area_perimeter(a, area);
      s.text("<polygon points=\"");
      for (std::size_t k = 0; k < perimeter.size(); ++k) s.text(k ? " " : "").xy(perimeter[k]);
      // The default axis's side is shaded too: it is what folds, and the rest stays.
      s.text(area.side != 0 ? "\" fill=\"#1d7a3a\" fill-opacity=\"0.25\"" : "\" fill=\"none\"")
          .text(" stroke=\"#1d7a3a\" stroke-opacity=\"0.7\" stroke-dasharray=\"").num(line * 4).text(" ")
          .num(line * 3).text("\" stroke-width=\"").num(line).text("\"/>\n");
    }
    // The outline.
    s.text("<polygon points=\"");
    for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) s.text(i ? " " : "").xy(a.mesh.vertices[i]);
    s.text("\" fill=\"none\" stroke=\"#222222\" stroke-width=\"").num(line * 1.5).text("\"/>\n");
    // Axes, numbered as in the analysis JSON.
    for (std::size_t i = 0; i < sites.axes.size(); ++i) {
      const FoldAxis& axis = sites.axes[i];
      const std::vector<Vec2> hinge = curved_hinge(part, i);
      if (hinge.empty()) {
        s.text("<line x1=\"").num(axis.from.x).text("\" y1=\"").num(-axis.from.y).text("\" x2=\"").num(axis.to.x)
            .text("\" y2=\"").num(-axis.to.y);
      } else {  // a curved crease, drawn along its curve
        s.text("<polyline points=\"");
        for (std::size_t k = 0; k < hinge.size(); ++k) s.text(k ? " " : "").xy(hinge[k]);
        s.text("\" fill=\"none\" stroke-linejoin=\"round");
      }
      s.text("\" stroke=\"#c0183c\" stroke-width=\"").num(line * 3).text("\" stroke-linecap=\"round\"/>\n");
      const Vec2 mid = hinge.empty() ? (axis.from + axis.to) * 0.5 : point_at_fraction(hinge, 0.5);
      s.text("<text x=\"").num(mid.x).text("\" y=\"").num(-mid.y).text("\" font-family=\"sans-serif\" font-size=\"")
          .num(size / 28).text("\" fill=\"#c0183c\" stroke=\"#ffffff\" stroke-width=\"").num(line * 0.8)
          .text("\" paint-order=\"stroke\" text-anchor=\"middle\">").text(std::to_string(i)).text("</text>\n");
    }
    s.text("</g>\n");
  }
  s.text("</svg>\n");
  return s.take();
}

}  // namespace orchid
