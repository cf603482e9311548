#include "core/extract/extract_bow_ties.h"
#include "core/extract/internal/polygon_complex.h"

#include <chrono>

namespace auxmesh {

ExtractResult extract_bow_ties(const Mesh& quads, const ExtractOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ExtractResult result;
  const Pairing pairing = find_bow_tie_pairing(quads, options.pairing);  // `quads` const: no copy, no maps
  result.pairing = pairing.counts();
  result.bow_tie_mesh = build_bow_tie_mesh(quads, pairing, options.merge);
  if (options.merge.adjust_corners) result.corners = adjust_bow_tie_corners(quads, result.bow_tie_mesh);
  const internal::FaceKindCounts counts = internal::count_face_kinds(result.bow_tie_mesh);
  result.bow_tie_faces = counts.bow_ties;
  result.internal_bow_tie_faces = counts.internal_bow_ties;
  result.gap_faces = counts.gaps;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace auxmesh
