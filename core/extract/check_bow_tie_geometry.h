// The geometric invariants of a bow tie mesh (beyond its topology): no vertex where the faces
// around it fold over each other, no face that overlaps itself, no corner that is (nearly) flat
// or (nearly) closed. A fold makes struts of the lattice cross; the lattice would then have to
// unite them.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>
#include <vector>

namespace auxmesh {

struct BowTieGeometryOptions {
  double flat_band_deg = 10.0;  // a corner within this of 180 degrees is (nearly) flat
  double min_corner_deg = 1.0;  // a corner below this, or above 360 minus this, is (nearly) closed
};

struct BowTieGeometryCheck {
  std::vector<Vertex> folded_vertices;   // where fan_winds_once is false
  std::vector<Face> overlapping_faces;   // where face_winds_once is false
  std::vector<Halfedge> flat_corners;    // the corner at target(h) of face(h), off the border
  std::vector<Halfedge> closed_corners;  // ditto, also on the border
  bool fold_free() const { return folded_vertices.empty() && overlapping_faces.empty(); }
  bool ok() const { return fold_free() && flat_corners.empty() && closed_corners.empty(); }
};

/// Checks every vertex's fan and every face. A corner is measured twice: about its vertex's mean
/// normal (where the fan folds) and in its face's own plane (about the face's Newell normal, the
/// plane the lattice builds the face's ring in; at a sharp crease the mean normal can lie 10-20
/// degrees off it and hide a needle corner); it is flat or closed when it is so in either.
/// \pre `mesh` is a valid polygon mesh.
BowTieGeometryCheck check_bow_tie_geometry(const Mesh& mesh, const BowTieGeometryOptions& options = {});

/// The corner angle (radians, in [0, 2 pi)) at target(h) of face(h), seen along `normal`:
/// counter-clockwise from the edge to the next corner to the edge to the previous one.
double corner_angle(const Mesh& mesh, Halfedge h, const Vector& normal);

/// corner_angle in the face's own plane (about its Newell normal).
double face_corner_angle(const Mesh& mesh, Halfedge h);

/// True when the face, in its own plane, turns once around its inside: its corners add up to
/// (n - 2) * 180 degrees. A face that runs back over itself (a needle corner of 360 degrees, an
/// edge through another corner) adds a full turn more.
bool face_winds_once(const Mesh& mesh, Face f);

/// True when the faces around v, seen along its mean normal, all face that way and their corners
/// at v wind once around it (interior vertex) or less than once (border vertex): the faces do
/// not fold over each other there.
bool fan_winds_once(const Mesh& mesh, Vertex v);

/// The mean normal at v: the sum of the vector areas (Newell) of the faces around it.
Vector mean_normal(const Mesh& mesh, Vertex v);

/// The invariants that break the lattice (flat corners do not), counted where adjust_bow_tie_corners
/// lowers them: at a vertex, 1 if its fan is folded plus its closed corners about its mean normal;
/// in a face, 1 if it overlaps itself plus its closed corners in its own plane.
std::size_t vertex_defects(const Mesh& mesh, Vertex v, const BowTieGeometryOptions& options = {});
std::size_t face_defects(const Mesh& mesh, Face f, const BowTieGeometryOptions& options = {});

/// True when face f of a bow tie mesh built from `quads` turns against every input face at its
/// corners' origins (`origin`: its v:origin_vertex map), what expect_valid_bow_tie_mesh refuses.
bool turned_against_input(const Mesh& quads, const Mesh& bow_ties, const Mesh::Property_map<Vertex, Vertex>& origin,
                          Face f);

}  // namespace auxmesh
