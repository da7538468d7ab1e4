// POV-Ray scene writer. Canvas and glTF coordinates are right-handed with the viewer
// on +z; POV-Ray is left-handed, so z is negated on the way out (x right and y up
// stay, and the camera's default handedness then matches).
#include "export/pov_writer.h"

#include <charconv>
#include <cstdio>
#include <string>

namespace orchid {

const char* quality_name(Quality quality) { return quality == Quality::Draft ? "draft" : "final"; }

std::optional<Quality> parse_quality(const std::string& text) {
  if (text == "draft") return Quality::Draft;
  if (text == "final") return Quality::Final;
  return std::nullopt;
}

std::string pov_identifier(const std::string& id, std::size_t index) {
  std::string out = "P" + std::to_string(index) + "_";
  for (char c : id) {
    if (out.size() >= std::to_string(index).size() + 2 + 30) break;
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    out += keep ? c : '_';
  }
  return out;
}

namespace {

class Out {
 public:
  Out& text(const char* s) {
    buf_ += s;
    return *this;
  }
  Out& text(const std::string& s) {
    buf_ += s;
    return *this;
  }
  // %.7g, by std::to_chars (the same digits as printf in the C locale, and faster).
  Out& num(double x) {
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, x == 0 ? 0.0 : x, std::chars_format::general, 7);  // never "-0"
    buf_.append(b, r.ptr);
    return *this;
  }
  // A POV-Ray vector from glTF coordinates (z negated).
  Out& point(Vec3 p) { return text("<").num(p.x).text(",").num(p.y).text(",").num(-p.z).text(">"); }
  Out& rgb(const Color& c) { return text("rgb <").num(c.r).text(",").num(c.g).text(",").num(c.b).text(">"); }
  std::string take() { return std::move(buf_); }

 private:
  std::string buf_;
};

// A comment line that cannot end early or look like a directive: printable ASCII, no '#'.
std::string comment_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (c >= 0x20 && c < 0x7f && c != '#') ? c : '?';
  return out;
}

// The part's texture. Materials beyond a base colour (image maps, bump maps,
// procedural pattern layers) go here, as further layers of this block.
void write_texture(Out& o, const Part& part, bool bare) {
  o.text("  texture {\n    pigment { color ").rgb(part.material.color).text(" }\n");
  if (bare) {
    o.text("  }\n");
    return;
  }
  // Petals are matte with a faint sheen; ambient stands in for light scattered
  // through the petal, which a direct-lighting render does not compute.
  o.text("    finish { ambient 0.10 diffuse 0.78 brilliance 1.1 specular 0.10 roughness 0.06 }\n  }\n");
}

void write_mesh(Out& o, const Part& part, std::size_t index, double scale, bool bare) {
  const Mesh3& m = part.mesh;
  o.text("// component \"").text(comment_safe(part.id)).text("\", ").text(kind_name(part.kind)).text(", layer ")
      .num(part.layer).text("\n");
  o.text("#declare ").text(pov_identifier(part.id, index)).text(" = mesh2 {\n  vertex_vectors { ")
      .num(static_cast<double>(m.positions.size()));
  for (const Vec3& p : m.positions) o.text(",\n    ").point(p * scale);
  o.text("\n  }\n  normal_vectors { ").num(static_cast<double>(m.normals.size()));
  for (const Vec3& n : m.normals) o.text(",\n    ").point(normalized(n));
  // POV-Ray's uv origin is the image's lower left corner, glTF's its upper left.
  o.text("\n  }\n  uv_vectors { ").num(static_cast<double>(m.uvs.size()));
  for (const Vec2& t : m.uvs) o.text(",\n    <").num(t.x).text(",").num(1 - t.y).text(">");
  o.text("\n  }\n  face_indices { ").num(static_cast<double>(m.triangles.size()));
  for (const Triangle& t : m.triangles) o.text(",\n    <").num(t[0]).text(",").num(t[1]).text(",").num(t[2]).text(">");
  o.text("\n  }\n  uv_mapping\n");
  write_texture(o, part, bare);
  // A petal is a sheet: light on either side shows on both (the normals face the viewer).
  if (!bare) o.text("  double_illuminate\n");
  o.text("}\nobject { ").text(pov_identifier(part.id, index)).text(" }\n\n");
}

}  // namespace

std::string write_pov(const Flower& flower, const PovOptions& options) {
  const double aspect = static_cast<double>(options.width) / options.height;
  const Camera cam = frame_flower(flower, options.view, aspect);
  const double r = cam.radius;
  Out o;
  o.text("// ").text(comment_safe(flower.name)).text(": written by orchidc, ").text(view_name(options.view))
      .text(" view, ").text(quality_name(options.quality)).text(options.bare ? " (bare)" : "")
      .text(" quality. Self-contained: it includes no other file.\n");
  o.text("#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 6 }\n\n");
  if (options.bare) {
    o.text("background { rgb <0.06, 0.07, 0.09> }\n");
  } else {
    // A dark backdrop, lighter toward the top, against which pale petals read well.
    // The gradient runs over directions from straight down (y = -1) to straight up.
    o.text("sky_sphere { pigment { gradient y color_map { [0.0 rgb <0.02, 0.02, 0.03>] [0.5 rgb <0.05, 0.055, 0.07>] "
           "[1.0 rgb <0.16, 0.17, 0.21>] } scale 2 translate -y } }\n");
  }
  o.text("camera {\n  perspective\n  location ").point(cam.location).text("\n  look_at ").point(cam.look_at)
      .text("\n  sky ").point(cam.sky).text("\n  right x*").num(aspect).text("\n  up y\n  angle ")
      .num(cam.horizontal_angle_degrees).text("\n}\n\n");

  // Key light above, left and in front; its shadows show folds and layers.
  const Vec3 key = cam.center + Vec3{-2, 3, 4} * r;
  o.text("light_source {\n  ").point(key).text("\n  color rgb 0.85\n");
  if (options.quality == Quality::Final && !options.bare) {
    // A soft key light; no jitter, so renders stay deterministic.
    o.text("  area_light <").num(r * 0.8).text(", 0, 0>, <0, ").num(r * 0.8).text(", 0>, 5, 5\n  adaptive 1\n  circular\n  orient\n");
  }
  o.text("}\n");
  if (!options.bare) {
    // Fill from the right, and a light from behind that shows through the thin parts.
    o.text("light_source { ").point(cam.center + Vec3{3, 1, 3} * r).text(" color rgb 0.12 shadowless }\n");
    o.text("light_source { ").point(cam.center + Vec3{1, 2, -4} * r).text(" color rgb 0.25 shadowless }\n");
  }
  o.text("\n");
  const double scale = metres_per_unit(flower.units);
  for (std::size_t i = 0; i < flower.parts.size(); ++i) write_mesh(o, flower.parts[i], i, scale, options.bare);
  return o.take();
}

}  // namespace orchid
