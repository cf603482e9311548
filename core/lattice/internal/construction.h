// Internal to build_lattice: the direct construction of the lattice solid (like Blender's
// Wireframe modifier, with border struts at full width) and the per-element parameters that
// the repair loop changes. Not part of the public API: use core/lattice/lattice.h.
#pragma once

#include "core/mesh/mesh_types.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace auxmesh::internal {

// A ring is a face of the input (index < number of faces) or a border loop, which is treated
// as the face of the hole it bounds: its "inset" goes outwards, so border struts get their
// full width too.
struct Ring {
  std::vector<Halfedge> halfedges;  // counter-clockwise seen from outside; corner i at source(halfedges[i])
  bool is_border = false;
};

enum class RingState : std::uint8_t {
  open,    // inset corners, walls around the hole (faces) or along the outside (border loops)
  filled,  // faces only: no hole, the face is capped top and bottom
  flush,   // border loops only: the outer wall stands on the border edges (half-width struts)
};

struct Parameters {
  std::vector<RingState> state;     // by ring
  std::vector<double> inset_scale;  // by ring: hole inset = scale * strut_width / 2
  // By ring (faces; empty: none): the hole's wall stands on the face normal, not on its corners'
  // vertex normals, so it does not lean over in the face plane (the band then twists from its
  // nodes, on the vertex normals, to the hole's edge).
  std::vector<bool> straight_walls;
  // By vertex, for each side: offset = scale * mitre * strut_thickness / 2. A side is thinned
  // alone where its offset surface folds (the concave side of a crease or thin part).
  std::vector<double> top_scale, bottom_scale;
};

enum class Part : std::uint8_t { top_band, bottom_band, wall, top_cap, bottom_cap };

struct TriangleOwner {
  std::uint32_t ring = 0;
  std::uint32_t corner = 0;
  Part part = Part::top_band;
};

// The fixed geometry of the input: rings, unit normals, mitre factors.
struct Frame {
  std::vector<Ring> rings;
  std::size_t faces = 0;  // rings [0, faces) are faces, the rest border loops
  std::vector<Vector> vertex_normal;
  std::vector<double> mitre;  // keeps the offset surfaces strut_thickness/2 from the faces
  std::vector<Vector> face_normal;
  // A face is flat when its projection on its mean plane keeps >= cos 60 deg of its area.
  // Curved faces (a gap band around a tube, a face across a sharp fold) keep their least-area
  // triangulation: it gives their normals and, since no hole can be inset in them, their caps.
  std::vector<bool> face_is_flat;
  std::vector<std::vector<std::array<std::size_t, 3>>> curved_face_triangles;  // corner indices
};

// Precondition: polygons is valid with no removed elements.
Frame make_frame(const Mesh& polygons);

struct InsetCheck {
  bool fits = false;
  std::vector<bool> diagonal_from_outer;  // per corner i: band split along P_i–Q_{i+1}
};

// Does the hole of face ring r open at inset distance `inset` with a band that tiles the face
// (2D check in the face plane, exact predicates on the projected coordinates)?
InsetCheck check_face_inset(const Mesh& polygons, const Frame& frame, std::size_t r, double inset);

// check_face_inset(...).fits for face f of `polygons` as it is now, in its own (Newell) plane,
// without a frame of the whole mesh (for faces whose corners move). False for a degenerate face.
bool face_hole_opens(const Mesh& polygons, Face f, double inset);

// A flat face as face_hole_opens tests it at any inset (what does not depend on the inset): for
// tests of one face at several insets.
struct FaceHole {
  struct Direction {  // a corner's inset displacement is inset / divisor along (bx, by) in (u, w)
    Vector u, w;
    double bx = 0, by = 0, divisor = 1;
    bool moves = false;  // false at a corner with an edge of zero length: it stays
  };
  struct Corner {
    Point point;
    Kernel::Point_2 projected;  // in the face plane's frame
    Direction direction;
  };
  Point origin;  // the face plane's frame: its first corner, two unit vectors
  Vector u, w;
  std::vector<Corner> corners;
};

// f as it is now, nullopt when it is degenerate or not flat (its hole opens at no inset).
std::optional<FaceHole> face_hole(const Mesh& polygons, Face f);
bool face_hole_opens(const FaceHole& hole, double inset);

struct Construction {
  Mesh solid;
  std::vector<TriangleOwner> owner;  // by face index of solid
  std::vector<Vertex> source;        // by vertex index of solid: its input vertex (null for hubs)
};

Construction construct(const Mesh& polygons, const Frame& frame, const Parameters& parameters, double strut_width,
                       double strut_thickness);

// p rounded to 32-bit floats, the precision of STL and 3MF files.
Point float_point(const Point& p);

// Before the last resort: CGAL's autorefinement of a closed triangle mesh (exact constructions):
// the self-intersecting parts are cut along their intersection curves and what lies inside is
// removed, which keeps the union; then rounded to float. nullopt when CGAL cannot (coplanar
// triple intersections, ambiguous contacts); the caller checks the result (it may be wrong where
// an intersection curve ends at a vertex, e.g. a folded vertex star).
std::optional<Mesh> autorefine_union(const Mesh& triangles);

// Before the last resort: the union of a closed triangle mesh with the alpha wrap of `region`
// (faces around what still collides; alpha_wrap_soup), by corefinement: the collisions end up
// strictly inside the wrap, the rest of the mesh keeps its sharp edges. Rounded to float;
// nullopt when CGAL fails. The caller checks the result.
std::optional<Mesh> unite_with_local_wrap(const Mesh& triangles, const std::vector<Face>& region, double alpha,
                                          double offset);

// The alpha wrap of a triangle soup, in double coordinates.
Mesh alpha_wrap_soup(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                     double alpha, double offset);

// Last resort: CGAL::alpha_wrap_3 around any triangle mesh (self-intersections allowed): a
// watertight, 2-manifold, intersection-free wrap at distance `offset`, details above `alpha` kept,
// in float coordinates.
Mesh alpha_wrap_solid(const Mesh& triangles, double alpha, double offset);

}  // namespace auxmesh::internal
