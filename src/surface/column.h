// The column (DESIGN.md section 3; sculpture paper section 8): a closed body inflated
// from its outline, as Teddy inflates a silhouette (Igarashi et al. 1999), with a
// circular cross-section about the outline's chordal axis (surface/chordal_axis.h).
//
// The column needs of the cutout stage only the pruned Teddy triangulation
// (cutout/teddy_pruning.h): Teddy's chordal axis is drawn on the same pruned
// triangulation the fold analysis finds its axes on, so a FoldAnalysis (which is one)
// can be passed as it is.
#pragma once

#include "cutout/teddy_pruning.h"
#include "geometry/mesh.h"

namespace orchid {

// `flat` is the level-of-detail mesh of the outline (surface/column_layout.h, or
// cutout/cutout_surface.h: its first boundary_count vertices are the ring,
// counter-clockwise), `teddy` the pruned Teddy triangulation of the same ring (its
// boundary-only CDT `mesh` and `pruned`; a FoldAnalysis of the ring is one).
//
// Returns a closed 2-manifold Mesh3 at z around `plane_z`: a front sheet over every
// vertex of `flat` at z = plane_z + h, h >= 0 the local height of the inflation (0 on the
// ring, about the local half-width on the axis), and a back sheet at z = plane_z - back * h
// over the interior vertices only, the two sharing the ring's vertices. Every triangle
// faces outward; normals are per vertex, uvs map the flat bounding box onto [0, 1]^2
// (v down, as the cutouts' do). `back` is taken as 0 (a flat back) when negative.
//
// Vertices, in order:
// - the vertices of `flat`, same order and same x, y (the front);
// - the midpoints of `flat`'s chords, edges that join two ring vertices not next to each
//   other on the ring (the ears at sharp corners have one): both sheets would be at
//   plane_z all along a chord and pinch the body there, so each is split at its midpoint,
//   which rises like any interior vertex (front too; none when `flat` has no chord);
// - the back copies of the interior vertices: flat's interior vertices, then the chord
//   midpoints, each in the same order as in the front.
// Triangles: the front ones (flat's, with the chords' neighbours split), then the back's.
//
// A ring of three vertices with no interior vertex gives a body of no volume.
Mesh3 build_column(const FlatMesh& flat, const TeddyTriangulation& teddy, double plane_z, double back = 0.25);

}  // namespace orchid
