// The field is represented per face as u = exp(4i theta) in a face frame (first edge, normal x
// first edge), so that the four directions of a cross are one complex number. Smoothness is
// |u_f - r_fg u_g|^2 over interior edges, r_fg the change of frame across the edge; alignment is
// w_f |u_f - c_f|^2. The minimiser solves one sparse Hermitian system (Eigen's LDLT).
#include "core/remesh/internal/cross_field.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <complex>

namespace auxmesh::internal {
namespace {

using Complex = std::complex<double>;

struct Frame {
  Vector e, b;  // orthonormal tangent basis of the face
};

Frame face_frame(const Mesh& m, Face f, const Vector& n) {
  const Halfedge h = m.halfedge(f);
  Vector e = m.point(m.target(h)) - m.point(m.source(h));
  e = e / std::sqrt(e.squared_length());
  return {e, CGAL::cross_product(n, e)};
}

double angle_in(const Frame& frame, const Vector& v) { return std::atan2(v * frame.b, v * frame.e); }

}  // namespace

CrossField smooth_cross_field(const Mesh& m, const std::vector<bool>& sharp) {
  const std::size_t n = m.number_of_faces();
  // Each face's normal once (the curvature loop below needs each face's three times).
  std::vector<Vector> normal(m.num_faces());
  for (Face f : m.faces()) normal[f.idx()] = CGAL::Polygon_mesh_processing::compute_face_normal(f, m);
  std::vector<Frame> frames(n);
  for (Face f : m.faces()) frames[f.idx()] = face_frame(m, f, normal[f.idx()]);

  // Alignment targets: feature edges (hard) and the curvature tensor of the face's edges (soft,
  // Cohen-Steiner & Morvan: sum of dihedral angle * length * e e^T; its eigenvectors are the
  // principal directions, equivalent under the cross's symmetry).
  std::vector<Complex> target(n, Complex(0, 0));
  std::vector<double> weight(n, 0.0);
  std::vector<double> anisotropy(n, 0.0);
  std::vector<bool> constrained(n, false);
  for (Face f : m.faces()) {
    const Frame& fr = frames[f.idx()];
    double a = 0, b = 0, c = 0;
    Complex feature(0, 0);
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Vector edge = m.point(m.target(h)) - m.point(m.source(h));
      const double length = std::sqrt(edge.squared_length());
      const double x = (edge * fr.e) / length, y = (edge * fr.b) / length;
      if (sharp[m.edge(h).idx()] || m.is_border(m.opposite(h))) {
        feature += length * std::polar(1.0, 4 * std::atan2(y, x));
        continue;
      }
      const Vector& n1 = normal[f.idx()];
      const Vector& n2 = normal[m.face(m.opposite(h)).idx()];
      const double dihedral = std::acos(std::clamp(n1 * n2, -1.0, 1.0));
      const double w = dihedral * length;
      a += w * x * x, b += w * x * y, c += w * y * y;
    }
    if (std::abs(feature) > 0) {
      target[f.idx()] = feature / std::abs(feature);
      constrained[f.idx()] = true;
    } else {
      anisotropy[f.idx()] = std::sqrt((a - c) * (a - c) + 4 * b * b);
      if (anisotropy[f.idx()] > 0) target[f.idx()] = std::polar(1.0, 2 * std::atan2(2 * b, a - c));
    }
  }
  // Curvature weights relative to the typical anisotropy, so the field's smoothness wins on
  // noisy, nearly isotropic regions and the principal directions win where they are clear.
  std::vector<double> sorted;
  for (std::size_t i = 0; i < n; ++i)
    if (anisotropy[i] > 0) sorted.push_back(anisotropy[i]);
  double typical = 1;
  if (!sorted.empty()) {
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 3 / 4, sorted.end());
    typical = sorted[sorted.size() * 3 / 4];
  }
  for (std::size_t i = 0; i < n; ++i) weight[i] = constrained[i] ? 100.0 : 0.1 * std::min(1.0, anisotropy[i] / typical);

  std::vector<Eigen::Triplet<Complex>> entries;
  std::vector<double> diagonal(n, 0.0);
  for (Edge e : m.edges()) {
    if (m.is_border(e) || sharp[e.idx()]) continue;  // no smoothing across features
    const Halfedge h = m.halfedge(e);
    const Face f = m.face(h), g = m.face(m.opposite(h));
    const Vector edge = m.point(m.target(h)) - m.point(m.source(h));
    // A direction at angle t in g's frame is at t + (alpha_f - alpha_g) in f's frame.
    const Complex r = std::polar(1.0, 4 * (angle_in(frames[f.idx()], edge) - angle_in(frames[g.idx()], edge)));
    entries.emplace_back(f.idx(), g.idx(), -r);
    entries.emplace_back(g.idx(), f.idx(), -std::conj(r));
    diagonal[f.idx()] += 1, diagonal[g.idx()] += 1;
  }
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  for (std::size_t i = 0; i < n; ++i) {
    // A small pull towards any target keeps the system definite on a component without one.
    const double w = std::max(weight[i], 1e-6);
    const Complex t = std::abs(target[i]) > 0 ? target[i] : Complex(1, 0);
    entries.emplace_back(i, i, diagonal[i] + w);
    rhs[i] = w * t;
  }
  Eigen::SparseMatrix<Complex> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver(system);
  Eigen::VectorXcd u = solver.solve(rhs);
  if (solver.info() != Eigen::Success) u = rhs;  // cannot happen for a definite system; keep the targets

  CrossField field;
  field.direction.resize(n);
  for (Face f : m.faces()) {
    const double theta = std::arg(u[f.idx()]) / 4;
    const Frame& fr = frames[f.idx()];
    field.direction[f.idx()] = std::cos(theta) * fr.e + std::sin(theta) * fr.b;
  }
  return field;
}

double misalignment(const CrossField& field, const Mesh& m, Face f, const Vector& edge) {
  const Vector& d = field.direction[f.idx()];
  const Vector n = CGAL::Polygon_mesh_processing::compute_face_normal(f, m);
  const Vector b = CGAL::cross_product(n, d);
  const double angle = std::atan2(edge * b, edge * d);
  const double s = std::sin(2 * angle);
  return s * s;
}

}  // namespace auxmesh::internal
