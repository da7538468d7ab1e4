// Bicubic B-spline surfaces with the uniform basis, written by hand (DESIGN.md section 2:
// ~100 lines, exactly testable). The orchid paper represents petals, sepals and the
// labellum as such surfaces (pen-and-paper orchid modelling, sections 3.3 and 3.4).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// The four uniform cubic B-spline basis functions at t in [0, 1]; they sum to 1.
std::array<double, 4> bspline_basis(double t);
// Their derivatives with respect to t.
std::array<double, 4> bspline_basis_derivative(double t);

// A control net of rows x columns points (each at least 4). The surface is the union of
// (rows - 3) x (columns - 3) patches; (u, v) in [0, 1]^2 runs over all of them, u along
// the columns of a row, v down the rows. With the uniform basis the surface starts at
// the B-spline's point of the second row and column, not at the net's corner: clamp()
// repeats the boundary rows and columns so that it does reach them.
class BSplineSurface {
 public:
  BSplineSurface(std::size_t rows, std::size_t columns, std::vector<Vec3> points);

  std::size_t rows() const { return rows_; }
  std::size_t columns() const { return columns_; }
  const Vec3& at(std::size_t row, std::size_t column) const { return points_[row * columns_ + column]; }
  Vec3& at(std::size_t row, std::size_t column) { return points_[row * columns_ + column]; }

  Vec3 point(double u, double v) const;
  // Partial derivatives with respect to u and v.
  std::pair<Vec3, Vec3> derivatives(double u, double v) const;
  // The unit normal, (dS/du x dS/dv) normalised; where that vanishes (a collapsed
  // edge), the normal a little inside the surface.
  Vec3 normal(double u, double v) const;

  // A grid of (nu + 1) x (nv + 1) vertices at equal parameter steps, with normals and
  // uvs (u across, v down, as glTF's texture coordinates run), triangulated
  // counter-clockwise seen from the side the normals face; triangles with no area (at a
  // collapsed edge) are left out.
  Mesh3 tessellate(std::size_t nu = 30, std::size_t nv = 30) const;

  // The same surface's net with its boundary rows and columns tripled, so that the
  // uniform B-spline interpolates the net's corners and runs along its boundary curves'
  // end points.
  BSplineSurface clamped() const;
  // The same surface's net with one row and column added beyond each boundary, the
  // boundary's reflection (2 P0 - P1): the uniform B-spline then interpolates the net's
  // corners and boundary curves' end points as clamped() does, but leaves them at the
  // net's own speed (P1 - P0) with no bending, where clamped() stops with zero
  // derivatives, crowding its last parameter steps into almost no distance.
  BSplineSurface natural() const;

 private:
  // The patch and local parameter of a global parameter over `count` control points.
  static std::pair<std::size_t, double> locate(double s, std::size_t count);
  std::size_t rows_, columns_;
  std::vector<Vec3> points_;
  double size_ = 0;  // the net's bounding box diagonal: what "no derivative" is measured against
};

}  // namespace orchid
