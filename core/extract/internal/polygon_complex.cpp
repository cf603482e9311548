#include "core/extract/internal/polygon_complex.h"
#include "core/extract/internal/face_adder.h"

#include "core/mesh/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace auxmesh::internal {

void remove_repeats(std::vector<Key>& keys) {
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  while (keys.size() > 1 && keys.front() == keys.back()) keys.pop_back();
}

bool has_repeated_key(const std::vector<Key>& keys) {
  if (keys.size() <= 16) {  // the polygons of bow tie meshes, nearly all: no sorted copy
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (std::find(keys.begin(), keys.begin() + std::ptrdiff_t(i), keys[i]) != keys.begin() + std::ptrdiff_t(i))
        return true;
    return false;
  }
  std::vector<Key> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

bool merge_across_edge(const std::vector<Key>& p, const std::vector<Key>& q, std::vector<Key>& out) {
  std::size_t common = 0;
  for (Key k : p) common += std::count(q.begin(), q.end(), k);
  if (common != 2) return false;
  const std::size_t n = p.size(), m = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Key a = p[i], b = p[(i + 1) % n];
    for (std::size_t j = 0; j < m; ++j) {
      if (q[j] != b || q[(j + 1) % m] != a) continue;
      out.clear();
      out.reserve(n + m - 2);
      for (std::size_t k = 1; k <= n; ++k) out.push_back(p[(i + k) % n]);  // b ... a
      for (std::size_t k = 2; k < m; ++k) out.push_back(q[(j + k) % m]);   // after a ... before b
      return true;
    }
  }
  return false;
}

Vector newell(const std::vector<Point>& pts) {
  Vector n(0, 0, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point &p = pts[i], &q = pts[(i + 1) % pts.size()];
    n = n +
        Vector((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()), (p.x() - q.x()) * (p.y() + q.y()));
  }
  return n;
}

bool merge_gaps(std::vector<KeyPolygon>& polygons, long a, long b, FaceKind kind) {
  if (a < 0 || b < 0 || a == b) return false;
  KeyPolygon &p = polygons[a], &q = polygons[b];
  if (!p.alive || !q.alive || p.kind != FaceKind::gap || q.kind != FaceKind::gap) return false;
  std::vector<Key> merged;
  if (!merge_across_edge(p.keys, q.keys, merged)) return false;
  p.keys.swap(merged);
  p.kind = kind;
  q.alive = false;
  return true;
}

namespace {

std::vector<Point> points_of(const std::vector<Key>& keys, const std::function<Point(Key)>& position) {
  std::vector<Point> pts;
  pts.reserve(keys.size());
  for (Key k : keys) pts.push_back(position(k));
  return pts;
}

bool degenerate(const std::vector<Key>& keys, const std::function<Point(Key)>& position) {
  const std::vector<Point> pts = points_of(keys, position);
  double longest = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    longest = std::max(longest, CGAL::squared_distance(pts[i], pts[(i + 1) % pts.size()]));
  return std::sqrt(newell(pts).squared_length()) <= 1e-9 * longest;
}

}  // namespace

void add_vertex_gap(std::vector<Key> keys, Key stay, const std::function<Vector()>& surface,
                    const std::function<Point(Key)>& position, std::vector<KeyPolygon>& polygons) {
  const auto first_stay = std::find(keys.begin(), keys.end(), stay);
  if (first_stay == keys.end()) {
    if (keys.size() >= 3) polygons.push_back({std::move(keys), FaceKind::gap, true, false});
    return;
  }
  std::rotate(keys.begin(), first_stay, keys.end());
  std::vector<Key> arc{stay};
  for (std::size_t i = 1; i <= keys.size(); ++i) {
    const Key k = i < keys.size() ? keys[i] : stay;
    if (k != stay) {
      arc.push_back(k);
      continue;
    }
    if (arc.size() >= 3) {
      const Vector n = newell(points_of(arc, position)), up = surface();
      // Folded over, or standing (nearly) upright on the surface: no area along it.
      const bool absorb = n * up <= 0.05 * std::sqrt(n.squared_length() * up.squared_length());
      polygons.push_back({arc, FaceKind::gap, true, absorb});
    }
    arc.assign(1, stay);
  }
}

FaceKindCounts count_face_kinds(const Mesh& mesh) {
  FaceKindCounts counts;
  const auto kind = mesh.property_map<Face, FaceKind>(prop::face_kind).first;
  for (Face f : mesh.faces()) {
    switch (kind[f]) {
      case FaceKind::bow_tie: ++counts.bow_ties; break;
      case FaceKind::internal_bow_tie: ++counts.internal_bow_ties; break;
      case FaceKind::gap: ++counts.gaps; break;
    }
  }
  return counts;
}

void absorb_degenerate_gaps(std::vector<KeyPolygon>& polygons, const std::function<Point(Key)>& position) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const KeyPolygon& p = polygons[i];
    if (p.alive && p.kind == FaceKind::gap && (p.absorb || degenerate(p.keys, position))) candidates.push_back(i);
  }
  if (candidates.empty()) return;
  std::unordered_map<std::uint64_t, long> owner;
  auto directed = [](Key a, Key b) { return (std::uint64_t(a) << 32) | b; };
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const auto& keys = polygons[i].keys;
    for (std::size_t k = 0; k < keys.size(); ++k)
      owner[directed(keys[k], keys[(k + 1) % keys.size()])] = static_cast<long>(i);
  }
  for (std::size_t i : candidates) {
    KeyPolygon& p = polygons[i];
    if (!p.alive) continue;
    // Across the longest side first: the chord that has no area on its other side.
    std::vector<std::size_t> sides(p.keys.size());
    std::iota(sides.begin(), sides.end(), 0);
    auto length = [&](std::size_t k) {
      return CGAL::squared_distance(position(p.keys[k]), position(p.keys[(k + 1) % p.keys.size()]));
    };
    std::sort(sides.begin(), sides.end(), [&](std::size_t a, std::size_t b) { return length(a) > length(b); });
    for (std::size_t k : sides) {
      const auto it = owner.find(directed(p.keys[(k + 1) % p.keys.size()], p.keys[k]));
      if (it == owner.end()) continue;
      const long j = it->second;
      if (merge_gaps(polygons, j, static_cast<long>(i), FaceKind::gap)) {
        const auto& merged = polygons[j].keys;
        for (std::size_t m = 0; m < merged.size(); ++m) owner[directed(merged[m], merged[(m + 1) % merged.size()])] = j;
        break;
      }
    }
  }
}

}  // namespace auxmesh::internal

namespace auxmesh::internal {

namespace {

void check_euler_characteristic(const Mesh& out, long euler_characteristic) {
  const long chi_out = long(out.number_of_vertices()) - long(out.number_of_edges()) + long(out.number_of_faces());
  if (chi_out != euler_characteristic)
    throw TopologyError("bow tie mesh: Euler characteristic " + std::to_string(chi_out) + " differs from the input's " +
                        std::to_string(euler_characteristic));
}

// Face by face with FaceAdder: where the polygons do not make a 2-manifold mesh, which face is
// refused (and the error) is what adding them in order says.
Mesh assemble_face_by_face(const std::vector<KeyPolygon>& polygons, std::size_t key_count,
                           const std::function<Point(Key)>& position, const std::function<KeyOrigin(Key)>& origin,
                           long euler_characteristic, long* failed) {
  Mesh out;
  auto kind = out.add_property_map<Face, FaceKind>(prop::face_kind, FaceKind::gap).first;
  auto origin_vertex = out.add_property_map<Vertex, Vertex>(prop::origin_vertex).first;
  auto origin_halfedge = out.add_property_map<Vertex, Halfedge>(prop::origin_halfedge).first;
  auto origin_fraction = out.add_property_map<Vertex, double>(prop::origin_fraction, 0.0).first;
  std::vector<Vertex> vertex_of(key_count, Vertex());
  std::vector<Vertex> corners;
  FaceAdder adder;
  std::size_t faces = 0, corner_count = 0;
  for (const KeyPolygon& p : polygons) {
    faces += p.alive ? 1 : 0;
    corner_count += p.alive ? p.keys.size() : 0;
  }
  // Every output vertex has degree 3 or more (nearly always), so it is a corner of 3 faces or more.
  out.reserve(corner_count / 3 + 16, corner_count / 2 + 16, faces);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const KeyPolygon& p = polygons[i];
    if (!p.alive) continue;
    corners.clear();
    for (Key key : p.keys) {
      Vertex& v = vertex_of[key];
      if (v == Vertex()) {
        v = out.add_vertex(position(key));
        const KeyOrigin o = origin(key);
        origin_vertex[v] = o.vertex;
        origin_halfedge[v] = o.along;
        origin_fraction[v] = o.fraction;
      }
      corners.push_back(v);
    }
    const Face f = adder.add(out, corners);
    if (f == Face() && failed) {
      *failed = static_cast<long>(i);
      return Mesh();
    }
    if (f == Face())
      throw TopologyError("bow tie mesh: " + std::string(to_string(p.kind)) + " face " + std::to_string(i) +
                          " would make the mesh non-manifold");
    kind[f] = p.kind;
  }
  check_euler_characteristic(out, euler_characteristic);
  return out;
}

}  // namespace

Mesh assemble_key_polygons(const std::vector<KeyPolygon>& polygons, std::size_t key_count,
                           const std::function<Point(Key)>& position, const std::function<KeyOrigin(Key)>& origin,
                           long euler_characteristic, long* failed) {
  // Vertices in the order their keys first come (as face by face), the alive polygons' corners
  // as one array, then the mesh written in one pass.
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertex_of(key_count, unused), corners, starts;
  std::vector<Key> key_of_vertex;
  std::vector<FaceKind> kinds;
  std::size_t corner_count = 0, face_count = 0;
  for (const KeyPolygon& p : polygons) {
    face_count += p.alive ? 1 : 0;
    corner_count += p.alive ? p.keys.size() : 0;
  }
  corners.reserve(corner_count);
  starts.reserve(face_count + 1);
  kinds.reserve(face_count);
  key_of_vertex.reserve(corner_count / 3 + 16);  // degree 3 or more, nearly always
  for (const KeyPolygon& p : polygons) {
    if (!p.alive) continue;
    starts.push_back(std::uint32_t(corners.size()));
    kinds.push_back(p.kind);
    for (Key key : p.keys) {
      std::uint32_t& v = vertex_of[key];
      if (v == unused) {
        v = std::uint32_t(key_of_vertex.size());
        key_of_vertex.push_back(key);
      }
      corners.push_back(v);
    }
  }
  starts.push_back(std::uint32_t(corners.size()));
  Mesh out;
  auto kind = out.add_property_map<Face, FaceKind>(prop::face_kind, FaceKind::gap).first;
  auto origin_vertex = out.add_property_map<Vertex, Vertex>(prop::origin_vertex).first;
  auto origin_halfedge = out.add_property_map<Vertex, Halfedge>(prop::origin_halfedge).first;
  auto origin_fraction = out.add_property_map<Vertex, double>(prop::origin_fraction, 0.0).first;
  out.resize(Mesh::size_type(key_of_vertex.size()), 0, 0);
  for (Vertex v : out.vertices()) {
    const Key key = key_of_vertex[v.idx()];
    out.point(v) = position(key);
    const KeyOrigin o = origin(key);
    origin_vertex[v] = o.vertex;
    origin_halfedge[v] = o.along;
    origin_fraction[v] = o.fraction;
  }
  // As many edges as the Euler characteristic allows (else the one pass fails, and face by face tells why).
  const long edges = long(key_of_vertex.size()) + long(kinds.size()) - euler_characteristic;
  if (edges < 0 || !add_faces_in_one_pass(out, corners, starts, std::size_t(edges)))
    return assemble_face_by_face(polygons, key_count, position, origin, euler_characteristic, failed);
  for (Face f : out.faces()) kind[f] = kinds[f.idx()];
  check_euler_characteristic(out, euler_characteristic);
  return out;
}

}  // namespace auxmesh::internal
