// Any valid surface -> a pure-quad mesh at a chosen cell size, following a smooth 4-direction
// field (docs/remesh.md). By default, fine isotropic triangles get a position field (a square
// lattice of the cell's size following the field, after Instant Meshes); edges whose ends share a
// lattice point are collapsed, and the lattice squares' halves paired across their diagonals.
// Where that cannot hold, and with RemeshMethod::triangle_pairing, isotropic triangles at the cell
// size are paired by a matching weighted by the field. Either way every face is then split into
// quads at its edge midpoints and centre, and the result relaxed on the input surface. Valid by
// construction: each step keeps a 2-manifold, oriented mesh with the input's topology (collapses
// only under the link condition), and the result is checked.
#pragma once

#include "core/mesh/mesh_topology.h"
#include "core/mesh/mesh_types.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace auxmesh {

enum class RemeshMethod {
  position_field,    // vertices at the points of a field-aligned lattice (Instant Meshes' position field)
  triangle_pairing,  // isotropic triangles paired along the cross field (Blossom-Quad)
};

struct RemeshOptions {
  // Exactly one of the two: the bow tie width in the mesh's units (quads about cell/2 on a
  // side, as `sheet` lays out its grid), or about how many quads to make.
  std::optional<double> cell;
  std::optional<std::size_t> quads;
  std::uint64_t seed = 1;       // breaks ties in the pairing: same seed, same mesh
  double sharp_angle_deg = 60;  // dihedral angle above which an edge is a sharp feature kept as a quad edge
  int relaxation_sweeps = 8;    // tangential smoothing of the quads on the input surface
  RemeshMethod method = RemeshMethod::position_field;  // falls back to triangle_pairing where it cannot hold
  int position_sweeps = 20;                            // Gauss-Seidel sweeps of the position field on the finest level
  // The position field's lattice steps made consistent by a minimum-cost flow before the collapse
  // (QuadriFlow's; docs/remesh.md step 5). Off by default: fewer singular vertices, but a larger
  // Hausdorff and mean distance on some meshes (docs/performance.md).
  bool lattice_flow = false;
  // Singular vertices cancelled on the final quads by edge rotations and diagonal collapses that
  // lower a valence energy (docs/remesh.md, step 9), before the relaxation; a change that leaves
  // the input farther from the quads is undone. The regular fraction rises on every mesh and
  // route; the Hausdorff distance stays within the seeds' spread (docs/performance.md). `lattice`
  // and `extract --cell` leave it out: at their cell it fills more bow tie faces.
  bool cancel_singular_pairs = true;
};

struct EdgeLengthStats {
  double mean = 0, min = 0, max = 0;
};

struct RemeshResult {
  Mesh quads;              // valid, oriented, pure-quad 2-manifold with the input's topology
  double cell = 0;         // the cell used (from options.quads when that was given)
  double target_edge = 0;  // cell / 2
  EdgeLengthStats edge_length;
  std::size_t irregular_vertices = 0;  // interior valence != 4, boundary valence != 3 (corners: 2)
  double regular_fraction = 0;
  std::size_t unpaired_triangles = 0;  // each became three quads around a valence-3 vertex
  std::size_t rotated_edges = 0;       // edge rotations that cancelled singular vertices
  // On the final quads (cancel_singular_pairs): rotations and diagonal collapses applied.
  std::size_t cancelling_rotations = 0, cancelling_collapses = 0;
  std::size_t sharp_edges = 0;  // input edges kept as features
  bool field_aligned = false;   // the position field's lattice was used (else the triangle pairing)
  double hausdorff = 0;         // two-sided, in the mesh's units
  double mean_distance = 0;     // mean of the two one-sided mean distances
  // Quads turned against the input's normal at the closest point: folds CGAL's isotropic
  // remeshing leaves on coarse, strongly curved inputs, which the relaxation could not undo, and
  // quads on parts thinner than the distance to the input, whose closest point is on the far side.
  std::size_t folded_faces = 0;
  TopologyStats input_topology, output_topology;
  std::size_t small_components = 0;  // input components with less area than one cell's square
  double seconds = 0;
};

/// Remeshes `surface` as above.
/// \pre `surface` is a valid, consistently oriented polygon Surface_mesh (build_checked_mesh with
///      require_quads = false), any face sizes, open or closed, any genus and components.
/// \throws InvalidOptionError naming cell or quads when neither or both are given, or the value is
///         not positive and finite (cell) or zero (quads); InvalidInputError for a mesh without
///         faces or area; TopologyError if the result would not be valid (a bug).
/// \post `quads` passes build_checked_mesh with quads required, and its Euler characteristic,
///       components and boundary loops equal the input's.
RemeshResult remesh_to_quads(const Mesh& surface, const RemeshOptions& options);

}  // namespace auxmesh
