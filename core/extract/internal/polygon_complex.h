// Internal: the polygons both bow tie meshes (quads and triangles) are assembled from. An output
// vertex is named by a key (an input halfedge it moved along, or an input vertex it stayed at);
// a polygon is a cycle of keys, and polygons that share a side in opposite directions are glued
// there. Shared by build_bow_tie_mesh and build_triangle_bow_tie_mesh.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace auxmesh::internal {

using Key = std::uint32_t;

struct KeyPolygon {
  std::vector<Key> keys;
  FaceKind kind = FaceKind::gap;
  bool alive = true;
  bool absorb = false;  // to be joined with a neighbouring gap (folded or without area)
};

// Removes cyclically repeated neighbours (a, a) so that identified corners count once.
void remove_repeats(std::vector<Key>& keys);

bool has_repeated_key(const std::vector<Key>& keys);

// Union of two polygons sharing exactly one edge (a->b in p, b->a in q) and no other corner.
bool merge_across_edge(const std::vector<Key>& p, const std::vector<Key>& q, std::vector<Key>& out);

// Twice the vector area of a polygon (Newell's method).
Vector newell(const std::vector<Point>& pts);

// Joins gap b into gap a (both alive gaps sharing exactly one side) as a face of `kind`.
bool merge_gaps(std::vector<KeyPolygon>& polygons, long a, long b, FaceKind kind);

// The gap around an input vertex from the images of its corners (counter-clockwise, repeats
// removed): one polygon or, where the vertex itself (key `stay`) is a corner of it (border,
// unpaired faces), one per run of moved corners. A run spanning more than a half turn comes out
// folded over, and one along a bent border or seam stands upright on the surface (whose normal
// at the vertex `surface` gives): such a piece is marked to be absorbed.
void add_vertex_gap(std::vector<Key> keys, Key stay, const std::function<Vector()>& surface,
                    const std::function<Point(Key)>& position, std::vector<KeyPolygon>& polygons);

// How many faces of a bow tie mesh are of each kind.
struct FaceKindCounts {
  std::size_t bow_ties = 0, internal_bow_ties = 0, gaps = 0;
};
FaceKindCounts count_face_kinds(const Mesh& bow_tie_mesh);

// Each gap marked `absorb`, or of (nearly) no area, joins a gap beside it (across its longest
// side first) instead of becoming a sliver face.
void absorb_degenerate_gaps(std::vector<KeyPolygon>& polygons, const std::function<Point(Key)>& position);

}  // namespace auxmesh::internal

namespace auxmesh::internal {

// Where an output vertex comes from: input vertex `vertex` moved along `along` (null: not
// moved) by `fraction` of its length.
struct KeyOrigin {
  Vertex vertex;
  Halfedge along;
  double fraction = 0;
};

// The mesh of the alive polygons (one vertex per key in use, faces carrying prop::face_kind, vertices
// prop::origin_*). \throws TopologyError if a face would make it non-manifold or its Euler
// characteristic would differ from `euler_characteristic` (bugs: checked rather than assumed).
// With `failed`, a polygon that cannot be added is not thrown for: its index goes there and an
// empty mesh is returned (the caller changes the polygons and tries again).
Mesh assemble_key_polygons(const std::vector<KeyPolygon>& polygons, std::size_t key_count,
                           const std::function<Point(Key)>& position, const std::function<KeyOrigin(Key)>& origin,
                           long euler_characteristic, long* failed = nullptr);

}  // namespace auxmesh::internal
