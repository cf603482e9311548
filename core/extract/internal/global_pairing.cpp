// The global pairing: a local search seeded by the greedy pairing (docs/method.md).
//
// The greedy search grows stripes outwards from one start, so where two fronts meet out of phase
// (around singular vertices, along seams between stripe families) lanes of quads are left without
// internal bow ties. Such a seam has ends, so both of its sides belong to one connected growth:
// it cannot be told apart as a domain of its own. The search therefore works on regions:
//  - fusion: where another pairing (the greedy's other restarts) differs from the current one, the
//    differing quads fall into connected parts around which the two agree; either pairing may be
//    taken on each part on its own merit;
//  - balls: a ball of quads around each lost quad (unpaired, or with no internal bow tie at its
//    upper corner) is unpaired and re-grown from one bow tie beside it at a time, so that its
//    stripes, in their phase, run through; then what is left is paired as the greedy's second
//    pass does. This moves a seam sideways where that shortens it or takes it onto singular
//    vertices and borders, where it costs less. Next to those, from two bow ties at once;
//  - phase domains: the islands of another phase that balls leave are re-grown whole from a
//    neighbouring domain;
//  - orientation: a bow tie next to a lost quad is turned around if that credits more quads.
// A move is kept only if, counted at the vertices of its region, it improves the counts. Then a
// simulated annealing over random balls and runs of turned bow ties, which also takes moves that
// change nothing in the counts (a seam moved sideways) and, early on, some worse ones.
// Then, once, whole runs of quad strips shifted by one quad (a seam moved by a row at once).
// The start decides much of the result (the greedy restarts differ by a factor of 2–3 in lost
// quads, and the kept one is chosen for its paired quads first): with options.starts > 1 the
// restarts that internally pair more are searched strictly too, and the best of them, if
// better, is annealed as well.
#include "core/extract/internal/global_pairing.h"

#include "core/extract/internal/flat_connectivity.h"
#include "core/extract/internal/parallel_tasks.h"
#include "core/extract/internal/stripe_walk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <random>

namespace auxmesh::internal {
namespace {

constexpr int max_passes = 8;                        // each pass tries every ball; most meshes settle in 3 or 4
constexpr int ball_radius = 3;                       // in quads, around a lost quad (2 or 4 alone do no better)
constexpr std::size_t seeds_per_ball = 4;            // bow ties beside a ball tried (8: 1% more, 1.6x slower)
constexpr int annealing_max_radius = 4;              // annealing balls have a random radius 1..4
constexpr double annealing_start_temperature = 1.5;  // in quads: a loss of 1 is taken with p = 0.51 at first
constexpr std::size_t max_strip = 256;               // quads of a strip walked for a shift
constexpr std::size_t annealing_phases = 8;          // anneal_in_parts: the cuts between parts move 7 times

// Which corner of face f (paired, with canonical halfedge h) is its upper opposite-edge corner.
template <class M>
Vertex upper_opposite_corner(const M& mesh, Face f, Halfedge h) {
  if (mesh.face(h) == f) return mesh.target(mesh.next(h));
  return mesh.source(mesh.prev(mesh.opposite(h)));
}

// How a move changes the paired quads and the internally paired quads.
struct Change {
  long paired = 0;
  long internally_paired = 0;
};

// One count up and the other not down: the rule that keeps global above greedy.
bool improves(const Change& change) {
  return (change.paired >= 0 && change.internally_paired > 0) || (change.paired > 0 && change.internally_paired >= 0);
}

// internal_bow_tie_credit at an interior vertex v of valence 4, from its four incoming halfedges
// in incoming_ccw's order.
template <class M>
int credit_from_corners(const M& mesh, const BowTieUp& up, Vertex v, const Halfedge* corners) {
  Halfedge move[4];
  for (int i = 0; i < 4; ++i) {
    move[i] = corner_move(mesh, up, mesh.face(corners[i]), v);
    if (move[i] == Halfedge()) return 0;
  }
  for (int i = 0; i < 2; ++i) {
    const int a = i, b = i + 1, c = (i + 2) % 4, d = (i + 3) % 4;
    if (move[a] != move[b] || move[c] != move[d] || move[a] == move[c]) continue;
    if (on_shared_edge(mesh, up, move[a]) || on_shared_edge(mesh, up, move[c])) continue;
    const Vertex u1 = mesh.source(corners[b]), u2 = mesh.source(corners[d]);
    if (u1 == u2) continue;
    if (corner_move(mesh, up, mesh.face(corners[b]), u1) == corner_move(mesh, up, mesh.face(corners[c]), u1) ||
        corner_move(mesh, up, mesh.face(corners[d]), u2) == corner_move(mesh, up, mesh.face(corners[a]), u2))
      continue;
    int below = 0;
    for (int k = 0; k < 4 && below < 2; ++k) {
      const Face f = mesh.face(corners[k]);
      if (upper_opposite_corner(mesh, f, up[f.idx()]) == v) ++below;
    }
    return below;
  }
  return 0;
}

// Whether the star of v (its four faces, `corners` as incoming_ccw lists them) is a 2 x 2 grid:
// four quads with nine distinct corners. Then credit_from_corners at v depends only on how each
// face is paired relative to its corner at v: which of its sides is shared, counted from the
// corner, and whether the bow tie starts in that face.
bool like_a_grid(const Mesh& mesh, const std::vector<Halfedge>& corners) {
  std::vector<Vertex> star;
  for (Halfedge k : corners) {
    if (mesh.degree(mesh.face(k)) != 4) return false;
    for (Vertex w : mesh.vertices_around_face(k)) star.push_back(w);
  }
  std::sort(star.begin(), star.end());
  return std::unique(star.begin(), star.end()) - star.begin() == 9;
}

// The site at the centre of a 2 x 2 grid for every pairing of its four faces: its credit
// (credit_from_corners) in bits 0-1, and bit 2 + k set where face k is one of the quads it
// credits (the first two below it in incoming_ccw's order, as GlobalPairing::lost counts them).
// Index: sum of 9^k c_k over the faces k in incoming_ccw's order, c_k = 0 unpaired, else 1 + the
// shared side's place in the face counted from the corner's incoming halfedge + 4 if the bow tie
// starts in face k. Computed once, from credit_from_corners itself.
const std::vector<unsigned char>& grid_sites() {
  static const std::vector<unsigned char> table = [] {
    Mesh grid;
    std::vector<Vertex> points;
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) points.push_back(grid.add_vertex(Point(x, y, 0)));
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x)
        grid.add_face(points[3 * y + x], points[3 * y + x + 1], points[3 * y + x + 4], points[3 * y + x + 3]);
    const Vertex centre = points[4];
    std::vector<Halfedge> corners;
    incoming_ccw(grid, centre, corners);
    std::vector<unsigned char> sites(9 * 9 * 9 * 9, 0);
    BowTieUp up(grid.number_of_faces());
    for (std::size_t index = 0; index < sites.size(); ++index) {
      std::size_t rest = index;
      for (Halfedge corner : corners) {
        const int code = int(rest % 9);
        rest /= 9;
        Halfedge shared = corner;  // the side `code` places on from the corner
        for (int turn = 0; code > 0 && turn < (code - 1) % 4; ++turn) shared = grid.next(shared);
        up[grid.face(corner).idx()] = code == 0 ? Halfedge() : code > 4 ? shared : grid.opposite(shared);
      }
      const int credit = credit_from_corners(grid, up, centre, corners.data());
      int site = credit, below = 0;
      for (std::size_t k = 0; k < 4 && credit > 0; ++k) {
        const Face f = grid.face(corners[k]);
        if (upper_opposite_corner(grid, f, up[f.idx()]) != centre) continue;
        if (below++ < 2) site |= 4 << k;
      }
      sites[index] = static_cast<unsigned char>(site);
    }
    return sites;
  }();
  return table;
}

// A face's code (GlobalPairing::code_of) as seen from one of its corners, the grid_credits
// index digit: row 9 x the corner's place in the face, column the code.
constexpr std::array<unsigned char, 36> seen_from_corner = [] {
  std::array<unsigned char, 36> seen{};
  for (int place = 0; place < 4; ++place)
    for (int code = 1; code < 9; ++code)
      seen[std::size_t(9 * place + code)] = static_cast<unsigned char>(1 + ((code - 1 - place) & 3) + ((code - 1) & 4));
  return seen;
}();

// The four entries of quad f in a per-quad array of four.
template <class T>
struct QuadSides {
  const T* first;
  const T* begin() const { return first; }
  const T* end() const { return first + 4; }
};
template <class T>
QuadSides<T> quad_sides(const std::vector<T>& per_quad, Face f) {
  return {per_quad.data() + 4 * std::size_t(f.idx())};
}

class GlobalPairing {
 public:
  GlobalPairing(const Mesh& mesh, BowTieUp& up)
      : surface_(mesh),
        mesh_(mesh),
        up_(up),
        is_quad_(mesh.number_of_faces(), 0),
        in_region_(mesh.number_of_faces(), 0),
        domain_(mesh.number_of_faces(), -1),
        changed_at_(mesh.number_of_faces(), 0),
        tried_at_(mesh.number_of_faces(), 0),
        strip_seen_(mesh.number_of_faces(), 0),
        vertex_stamp_(mesh.number_of_vertices(), 0),
        edge_stamp_(mesh.number_of_edges(), 0) {
    for (Face f : mesh.faces()) is_quad_[f.idx()] = mesh.degree(f) == 4;
    // Internal bow ties form only at interior vertices of valence 4: the others are never counted.
    // Their four corners are listed once, and each one's credit is kept for the current pairing.
    may_carry_.assign(mesh.number_of_vertices(), 0);
    first_corner_.assign(mesh.number_of_vertices(), 0);
    position_.assign(mesh.number_of_halfedges(), 0);
    for (Face f : mesh.faces()) {
      unsigned char at = 0;
      for (Halfedge k : mesh.halfedges_around_face(mesh.halfedge(f))) position_[k.idx()] = at++;
    }
    std::vector<Halfedge> around;
    for (Vertex v : mesh.vertices()) {
      if (mesh.is_border(v)) continue;
      incoming_ccw(mesh, v, around);
      if (around.size() != 4) continue;
      may_carry_[v.idx()] = like_a_grid(mesh, around) ? 2 : 1;
      first_corner_[v.idx()] = corners_of_.size();
      corners_of_.insert(corners_of_.end(), around.begin(), around.end());
      for (Halfedge k : around) {
        corner_faces_.push_back(mesh.face(k));
        corner_rows_.push_back(static_cast<unsigned char>(9 * position_[k.idx()]));
      }
    }
    across_.assign(4 * mesh.number_of_faces(), Face());
    corners_of_quad_.assign(4 * mesh.number_of_faces(), Vertex());
    for (Face f : mesh.faces()) {
      if (!is_quad_[f.idx()]) continue;
      std::size_t at = 4 * f.idx();
      for (Halfedge k : mesh.halfedges_around_face(mesh.halfedge(f))) {
        if (!mesh.is_border(mesh.opposite(k))) across_[at] = mesh.face(mesh.opposite(k));
        corners_of_quad_[at++] = mesh.target(k);
      }
    }
    slot_in_star_.assign(4 * mesh.number_of_faces(), 0);
    for (Vertex v : mesh.vertices())
      for (std::size_t k = 0; may_carry_[v.idx()] == 2 && k < 4; ++k) {
        const Halfedge corner = corners_of_[first_corner_[v.idx()] + k];
        slot_in_star_[4 * std::size_t(mesh.face(corner).idx()) + position_[corner.idx()]] =
            static_cast<unsigned char>(k);
      }
    open_.assign(mesh.number_of_faces(), 0);
    between_quads_.assign(mesh.number_of_halfedges(), 0);
    for (Halfedge h : mesh.halfedges())
      if (!mesh.is_border(h) && !mesh.is_border(mesh.opposite(h))) {
        const Face q = mesh.face(h), r = mesh.face(mesh.opposite(h));
        between_quads_[h.idx()] = q != r && is_quad_[q.idx()] && is_quad_[r.idx()];
      }
    code_.resize(mesh.number_of_faces());
    for (Face f : mesh.faces()) code_[f.idx()] = code_of(f, up_[f.idx()]);
    count_all_credits();
  }

  // The strict local search: fusion with each proposal, then the moves until none is kept.
  void improve_strictly(const std::vector<BowTieUp>& proposals) {
    for (const BowTieUp& proposal : proposals) fuse(proposal);
    descend();
  }

  // The annealing from the current pairing, then the strict moves once more.
  void anneal_and_descend(const GlobalPairingOptions& options) {
    if (options.annealing_moves_per_quad == 0) return;
    std::size_t quads = 0;
    for (char q : is_quad_) quads += q ? 1 : 0;
    const std::size_t moves = std::min(options.annealing_max_moves, options.annealing_moves_per_quad * quads);
    const std::size_t parts =
        options.annealing_parts <= 1 || options.annealing_quads_per_part == 0
            ? 1
            : std::clamp<std::size_t>(quads / options.annealing_quads_per_part, 1, options.annealing_parts);
    if (parts > 1)
      anneal_in_parts(moves, parts, options.seed, thread_count(options.threads));
    else
      anneal({.total = moves, .first = 0, .span = moves, .moves = moves, .seed = options.seed});
    descend();
    // Whole runs of a strip shifted, once: in every pass they changed the search's path without
    // doing better, at the end they still find a little (docs/performance.md). The other moves
    // again where that changed something.
    const std::size_t accepted = stats_.accepted_moves;
    strip_moves();
    if (stats_.accepted_moves != accepted) descend();
  }

  const GlobalPairingStats& stats() const { return stats_; }
  KeptCounts kept_counts() {
    KeptCounts counts;
    for (Vertex v : surface_.vertices()) counts.credit.push_back(credit(site_[v.idx()]));
    for (Face f : surface_.faces()) counts.lost.push_back(lost(f) ? 1 : 0);
    return counts;
  }
  long paired_quads() const {
    long paired = 0;
    for (Face f : surface_.faces()) paired += this->paired(f) ? 1 : 0;
    return paired;
  }
  long internally_paired_quads() const {
    long credited = 0;
    for (unsigned char site : site_) credited += credit(site);
    return credited;
  }
  // Those of another pairing of the same mesh (through the Mesh: a second caller of the flat
  // connectivity's instance makes GCC stop inlining corner_move into it, 8 % more instructions).
  long internally_paired_quads_of(const BowTieUp& other) const {
    long credited = 0;
    for (Vertex v : surface_.vertices())
      if (may_carry_[v.idx()]) credited += credit_from_corners(surface_, other, v, corners_at(v));
    return credited;
  }
  // Whether this search's pairing is better than that of `other`: more internally paired quads,
  // or as many and more paired ones.
  bool better_than(const GlobalPairing& other) const {
    const long inner = internally_paired_quads(), other_inner = other.internally_paired_quads();
    return inner > other_inner || (inner == other_inner && paired_quads() > other.paired_quads());
  }

 private:
  bool paired(Face f) const { return up_[f.idx()] != Halfedge(); }
  Face partner(Face f) const {
    const Halfedge h = up_[f.idx()];
    const Face q = mesh_.face(h);
    return q == f ? mesh_.face(mesh_.opposite(h)) : q;
  }
  Face neighbour(Halfedge h) const {
    const Halfedge o = mesh_.opposite(h);
    return mesh_.is_border(o) ? Face() : mesh_.face(o);
  }
  // Whether h joins two distinct unpaired quads of the region.
  [[gnu::always_inline]] bool can_pair_in_region(Halfedge h) const {
    return h != Halfedge() && between_quads_[h.idx()] && open_[mesh_.face(h).idx()] &&
           open_[mesh_.face(mesh_.opposite(h)).idx()];
  }
  [[gnu::always_inline]] void pair(Halfedge h) {
    const Face q = mesh_.face(h), r = mesh_.face(mesh_.opposite(h));
    up_[q.idx()] = up_[r.idx()] = h;
    open_[q.idx()] = open_[r.idx()] = 0;
    code_[q.idx()] = static_cast<unsigned char>(5 + position_[h.idx()]);
    code_[r.idx()] = static_cast<unsigned char>(1 + position_[mesh_.opposite(h).idx()]);
  }
  // Every change of the pairing goes through pair() or set_up(), which keep code_ with up_.
  void set_up(Face f, Halfedge h) {
    up_[f.idx()] = h;
    code_[f.idx()] = code_of(f, h);
    open_[f.idx()] = in_region_[f.idx()] && h == Halfedge();
  }
  // set_up for a face of the region.
  void set_up_in_region(Face f, Halfedge h) {
    up_[f.idx()] = h;
    code_[f.idx()] = code_of(f, h);
    open_[f.idx()] = h == Halfedge();
  }
  // 0 unpaired, else 1 + the place of the shared side in f + 4 if the bow tie starts in f.
  unsigned char code_of(Face f, Halfedge h) const {
    if (h == Halfedge()) return 0;
    const bool starts = mesh_.face(h) == f;
    return static_cast<unsigned char>(1 + position_[(starts ? h : mesh_.opposite(h)).idx()] + (starts ? 4 : 0));
  }

  // A vertex's credit depends only on the pairing of its own faces: the credits are kept per
  // vertex and a move recounts them only at the corners of the faces it changed.
  const Halfedge* corners_at(Vertex v) const { return &corners_of_[first_corner_[v.idx()]]; }
  // The site at v: its credit, and where v is like_a_grid which of its faces it credits (as
  // grid_sites).
  unsigned char fresh_site(Vertex v) const {
    if (may_carry_[v.idx()] != 2) return static_cast<unsigned char>(credit_from_corners(mesh_, up_, v, corners_at(v)));
    // Each face's bow tie as seen from its corner at v, then the grid's credit for those four.
    const std::size_t first = first_corner_[v.idx()];
    const Face* faces = &corner_faces_[first];
    const unsigned char* rows = &corner_rows_[first];
    std::size_t index = 0;
    for (int k = 3; k >= 0; --k) index = 9 * index + seen_from_corner[rows[k] + code_[faces[k].idx()]];
    return grid_sites_[index];
  }
  static int credit(unsigned char site) { return site & 3; }
  void count_all_credits() {
    site_.assign(surface_.number_of_vertices(), 0);
    for (Vertex v : surface_.vertices())
      if (may_carry_[v.idx()]) site_[v.idx()] = fresh_site(v);
  }
  // Grows the stripes of `seeds_` (consumed) into the region.
  // (Function objects forced inline: GCC does not always inline the lambdas into the walk.)
  struct CanPairInRegion {
    const GlobalPairing* search;
    [[gnu::always_inline]] bool operator()(Halfedge h) const { return search->can_pair_in_region(h); }
  };
  struct Pair {
    GlobalPairing* search;
    [[gnu::always_inline]] void operator()(Halfedge h) const { search->pair(h); }
  };
  [[gnu::flatten]] void grow() { grow_stripes(mesh_, seeds_, CanPairInRegion{this}, Pair{this}, stripe_); }

  // The region: faces with their partners, so that unpairing it leaves no half bow tie behind.
  void add_to_region(Face f) {
    if (f == Face() || in_region_[f.idx()] || !is_quad_[f.idx()]) return;
    if (!paired(f)) {
      in_region_[f.idx()] = 1;
      region_.push_back(f);
      open_[f.idx()] = 1;
      return;
    }
    // The partner, whose own partner is f (so no deeper). Both or neither: in a part of the
    // annealing (anneal_in_parts) a partner outside the part is not a quad there.
    const Face p = partner(f);
    if (!is_quad_[p.idx()]) return;
    in_region_[f.idx()] = 1;
    region_.push_back(f);
    open_[f.idx()] = 0;
    if (in_region_[p.idx()]) return;
    in_region_[p.idx()] = 1;
    open_[p.idx()] = 0;
    region_.push_back(p);
  }
  void clear_region() {
    for (Face f : region_) in_region_[f.idx()] = open_[f.idx()] = 0;
    region_.clear();
  }

  // The change of the counts by the region's new pairing against `saved_`: its paired quads, and
  // the credits at the corners of the quads whose pairing changed (the only ones it can affect).
  // The new credits wait in `recounted_` until the move is kept.
  Change region_change() {
    ++stamp_;
    recounted_.clear();
    Change change;
    for (std::size_t i = 0; i < region_.size(); ++i) {
      const Face f = region_[i];
      if (up_[f.idx()] == saved_[i]) continue;
      change.paired += long(paired(f)) - long(saved_[i] != Halfedge());
      for (const Vertex v : quad_sides(corners_of_quad_, f)) {
        if (vertex_stamp_[v.idx()] == stamp_) continue;
        vertex_stamp_[v.idx()] = stamp_;
        if (!may_carry_[v.idx()]) continue;
        const unsigned char site = fresh_site(v);
        if (site == site_[v.idx()]) continue;
        change.internally_paired += credit(site) - credit(site_[v.idx()]);
        recounted_.emplace_back(v, site);
      }
    }
    return change;
  }
  void keep_recounted_credits() {
    for (const auto& [v, site] : recounted_) site_[v.idx()] = site;
  }

  // Keeps the region's new pairing if it is better; else puts back `saved_`.
  bool keep_if_better() {
    ++stats_.tried_moves;
    if (improves(region_change())) {
      keep_recounted_credits();
      ++stats_.accepted_moves;
      ++move_;
      for (Face f : region_) changed_at_[f.idx()] = move_;
      return true;
    }
    put_back_region();
    return false;
  }
  void put_back_region() {
    for (std::size_t i = 0; i < region_.size(); ++i) set_up_in_region(region_[i], saved_[i]);
  }
  void save_region() {
    saved_.clear();
    for (Face f : region_) saved_.push_back(up_[f.idx()]);
  }

  void fuse(const BowTieUp& proposal) {
    std::vector<Face> stack, done;
    for (Face seed : surface_.faces()) {
      if (up_[seed.idx()] == proposal[seed.idx()] || in_region_[seed.idx()]) continue;
      in_region_[seed.idx()] = 1;
      stack.assign(1, seed);
      while (!stack.empty()) {
        const Face f = stack.back();
        stack.pop_back();
        region_.push_back(f);
        for (Halfedge k : mesh_.halfedges_around_face(f)) {
          const Face n = neighbour(k);
          if (n == Face() || in_region_[n.idx()] || up_[n.idx()] == proposal[n.idx()]) continue;
          in_region_[n.idx()] = 1;
          stack.push_back(n);
        }
      }
      // Both pairings' partners of a differing quad differ too, and are its edge neighbours. A
      // part of more than half the quads is nearly the whole other restart, which lost to this
      // one: not worth counting.
      if (2 * region_.size() <= surface_.number_of_faces()) {
        save_region();
        for (Face f : region_) set_up(f, proposal[f.idx()]);
        keep_if_better();
      }
      done.insert(done.end(), region_.begin(), region_.end());  // marked until the sweep ends
      region_.clear();
    }
    for (Face f : done) in_region_[f.idx()] = open_[f.idx()] = 0;
  }

  // The bow ties just outside the region, one halfedge each, in the order met (in `around_`, kept
  // until the next call).
  const std::vector<Halfedge>& bow_ties_around_region() {
    std::vector<Halfedge>& around = around_;
    around.clear();
    ++stamp_;
    for (Face f : region_)
      for (const Face n : quad_sides(across_, f)) {
        if (n == Face() || in_region_[n.idx()] || !paired(n)) continue;
        const Halfedge h = up_[n.idx()];
        if (edge_stamp_[mesh_.edge(h).idx()] == stamp_) continue;
        edge_stamp_[mesh_.edge(h).idx()] = stamp_;
        around.push_back(h);
      }
    return around;
  }

  // Unpairs the region and grows into it the stripes of the bow ties `from` just outside it.
  void regrow_from(std::initializer_list<Halfedge> from) { regrow_from(from.begin(), from.end()); }
  template <class Iterator>
  void regrow_from(Iterator begin, Iterator end) {
    for (Face f : region_) set_up_in_region(f, Halfedge());
    seeds_.clear();
    for (Iterator h = begin; h != end; ++h)
      for (Halfedge w : {step_up(mesh_, *h), step_down(mesh_, *h), stripe_left(mesh_, *h), stripe_right(mesh_, *h)})
        if (can_pair_in_region(w)) seeds_.push_back(w);
    grow();
    pair_leftovers();
  }

  // Quads of the region the grown stripes did not reach: as the greedy's second pass, paired away
  // from a paired neighbour (with the quad on the far side), else with any free neighbour.
  void pair_leftovers() {
    for (Face q : region_) {
      if (paired(q)) continue;
      Halfedge chosen;
      for (Halfedge k : mesh_.halfedges_around_face(q)) {
        const Face n = neighbour(k);
        const Halfedge far_side = mesh_.next(mesh_.next(k));
        if (n != Face() && paired(n) && can_pair_in_region(far_side)) {
          chosen = far_side;
          break;
        }
      }
      for (Halfedge k : mesh_.halfedges_around_face(q))
        if (chosen == Halfedge() && can_pair_in_region(k)) chosen = k;
      if (chosen == Halfedge()) continue;
      seeds_.clear();
      seeds_.push_back(chosen);
      grow();
    }
  }

  // Unpaired, or without an internal bow tie at its upper corner.
  bool lost(Face f) {
    if (!is_quad_[f.idx()]) return false;
    const int code = code_[f.idx()];
    if (code == 0) return true;
    // upper_opposite_corner: one past the shared side where the bow tie starts, else two.
    const std::size_t at = 4 * std::size_t(f.idx()) + std::size_t(((code - 1) + 2 - ((code - 1) >> 2)) & 3);
    const Vertex corner = corners_of_quad_[at];
    const unsigned char site = site_[corner.idx()];
    if (!may_carry_[corner.idx()] || credit(site) == 0) return true;
    if (may_carry_[corner.idx()] == 2) return (site & (4 << slot_in_star_[at])) == 0;
    if (credit(site) == 1) return false;  // f is the one quad below
    // A site credits the first two quads below it, in incoming_ccw's order: a third is lost too
    // (where two bow ties of one stripe meet head to head).
    int below = 0;
    const Halfedge* corners = corners_at(corner);
    for (int k = 0; k < 4; ++k) {
      const Face g = mesh_.face(corners[k]);
      if (upper_opposite_corner(mesh_, g, up_[g.idx()]) != corner) continue;
      if (g == f) return below >= 2;
      ++below;
    }
    return false;
  }

  // Whether a corner of f cannot carry an internal bow tie.
  bool near_singular(Face f) const {
    for (Halfedge k : mesh_.halfedges_around_face(f))
      if (!may_carry_[mesh_.target(k).idx()]) return true;
    return false;
  }

  // The region: quads within ball_radius steps of `center` (with their partners).
  void ball_around(Face center, int radius = ball_radius) {
    ring_.assign(1, center);
    add_to_region(center);
    for (int step = 0; step < radius; ++step) {
      next_ring_.clear();
      for (Face f : ring_)
        for (const Face n : quad_sides(across_, f)) {
          if (n == Face() || in_region_[n.idx()] || !is_quad_[n.idx()]) continue;
          const std::size_t size = region_.size();
          add_to_region(n);
          next_ring_.insert(next_ring_.end(), region_.begin() + std::ptrdiff_t(size), region_.end());
        }
      ring_.swap(next_ring_);
    }
  }

  // Whether a move changed the region or the ring around it since `center`'s ball was last tried.
  bool changed_since_tried(Face center) const {
    for (Face f : region_) {
      if (changed_at_[f.idx()] >= tried_at_[center.idx()]) return true;
      for (const Face n : quad_sides(across_, f)) {
        if (n != Face() && changed_at_[n.idx()] >= tried_at_[center.idx()]) return true;
      }
    }
    return false;
  }

  // A ball around every lost quad, re-grown from a few bow ties beside it in turn (one at a time:
  // growing from all sides at once would meet out of phase again); balls already tried are tried
  // again only after something near them changed.
  void ball_moves() {
    for (Face center : surface_.faces()) {
      if (!lost(center)) continue;
      ball_around(center);
      if (tried_at_[center.idx()] == 0 || changed_since_tried(center)) {
        const std::vector<Halfedge>& around = bow_ties_around_region();
        const std::size_t tries = std::min(around.size(), seeds_per_ball);
        save_region();
        bool kept = false;
        for (std::size_t t = 0; t < tries && !kept; ++t) {
          regrow_from({around[t * around.size() / tries]});
          kept = keep_if_better();
        }
        // Next to a vertex without internal bow ties (singular, border), stripes of two phases
        // may have to meet there: two seeds at once, far apart around the ball (all pairs of the
        // four, or pairs everywhere, cost more and do no better).
        if (near_singular(center))
          for (std::size_t t = 0; 2 * t < tries && !kept; ++t) {
            regrow_from({around[t * around.size() / tries], around[(2 * t + tries) * around.size() / (2 * tries)]});
            kept = keep_if_better();
          }
        tried_at_[center.idx()] = move_ + 1;  // changes from now on count as after the try
      }
      clear_region();
    }
  }

  // The quad strip through f across its halfedge k (a chain of quads, each left by the edge
  // opposite the one it was entered by), both ways until a border, a non-quad or a quad met
  // before, at most max_strip quads: strip_ in order, crossing_[i] the halfedge of strip_[i]
  // towards strip_[i + 1]. Returns the position of f in it.
  std::size_t walk_strip(Face f, Halfedge k) {
    ++strip_stamp_;
    strip_seen_[f.idx()] = strip_stamp_;
    auto walk = [this](Halfedge h, std::vector<Face>& faces, std::vector<Halfedge>& entered, std::size_t most) {
      faces.clear();
      entered.clear();
      while (faces.size() < most) {
        const Halfedge o = mesh_.opposite(h);
        const Face n = mesh_.face(o);
        if (n == Face() || !is_quad_[n.idx()] || strip_seen_[n.idx()] == strip_stamp_) break;
        strip_seen_[n.idx()] = strip_stamp_;
        faces.push_back(n);
        entered.push_back(o);
        h = mesh_.next(mesh_.next(o));
      }
    };
    walk(mesh_.next(mesh_.next(k)), back_, back_entered_, max_strip / 2);
    strip_.assign(back_.rbegin(), back_.rend());
    crossing_.assign(back_entered_.rbegin(), back_entered_.rend());  // entered from the next one
    const std::size_t at = strip_.size();
    strip_.push_back(f);
    crossing_.push_back(k);
    walk(k, back_, back_entered_, max_strip - strip_.size());
    for (std::size_t i = 0; i < back_.size(); ++i) {
      strip_.push_back(back_[i]);
      crossing_.push_back(mesh_.next(mesh_.next(back_entered_[i])));
    }
    return at;
  }

  // Whether strip_[i] is unpaired or paired with its neighbour in the strip.
  bool along_strip(std::size_t i) const {
    const Halfedge u = up_[strip_[i].idx()];
    if (u == Halfedge()) return true;
    const Edge e = mesh_.edge(u);
    return (i + 1 < strip_.size() && mesh_.edge(crossing_[i]) == e) || (i > 0 && mesh_.edge(crossing_[i - 1]) == e);
  }

  // The bow tie on the edge of c, oriented as most bow ties next to it up and down its stripe.
  Halfedge oriented(Halfedge c) const {
    auto continued = [this](Halfedge h) {
      int n = 0;
      for (Halfedge w : {step_up(mesh_, h), step_down(mesh_, h)})
        if (w != Halfedge() && !mesh_.is_border(w) && up_[mesh_.face(w).idx()] == w) ++n;
      return n;
    };
    const Halfedge o = mesh_.opposite(c);
    return continued(o) > continued(c) ? o : c;
  }

  // Shifts by one quad the bow ties on `strips` parallel quad strips, the first through f across
  // its halfedge k, the others beside it (on the side of next(k), or of prev(k)): on each, the
  // run of quads around the start that are unpaired or paired along the strip is paired along it
  // in the other phase, then what is left as the greedy's second pass does. Leaves the region
  // set and `saved_` holding its old pairing; false (nothing changed, no region) if there is
  // nothing to shift.
  bool shift_strips(Face f, Halfedge k, int strips, bool on_next_side) {
    new_pairs_.clear();
    for (int s = 0; s < strips; ++s) {
      if (s > 0) {
        const Halfedge side = mesh_.opposite(on_next_side ? mesh_.next(k) : mesh_.prev(k));
        if (mesh_.is_border(side) || !is_quad_[mesh_.face(side).idx()]) break;
        f = mesh_.face(side);
        k = on_next_side ? mesh_.next(side) : mesh_.prev(side);
      }
      const std::size_t at = walk_strip(f, k);
      if (!along_strip(at)) break;
      std::size_t first = at, last = at;
      while (first > 0 && along_strip(first - 1)) --first;
      while (last + 1 < strip_.size() && along_strip(last + 1)) ++last;
      // The phase now: that of the bow tie nearest the start.
      std::size_t phase = first + 1;
      for (std::size_t d = 0; d <= last - first && phase > first; ++d) {
        if (at + d < last && present(crossing_[at + d]))
          phase = first + (at + d - first) % 2;
        else if (at >= first + d && at - d < last && present(crossing_[at - d]))
          phase = first + (at - d - first) % 2;
      }
      for (std::size_t i = phase == first ? first + 1 : first; i < last; i += 2) new_pairs_.push_back(crossing_[i]);
      for (std::size_t i = first; i <= last; ++i) add_to_region(strip_[i]);
    }
    if (new_pairs_.empty()) {
      clear_region();
      return false;
    }
    save_region();
    for (Face g : region_) set_up_in_region(g, Halfedge());
    for (Halfedge c : new_pairs_)
      if (can_pair_in_region(c)) pair(oriented(c));
    pair_leftovers();
    return true;
  }

  // The strips through each lost quad, both ways, shifted one, two or three side by side.
  void strip_moves() {
    constexpr std::pair<int, bool> bands[] = {{1, true}};
    for (Face center : surface_.faces())
      for (Halfedge k : {mesh_.halfedge(center), mesh_.next(mesh_.halfedge(center))})
        for (const auto& [strips, on_next_side] : bands) {
          if (!lost(center) || !shift_strips(center, k, strips, on_next_side)) continue;
          keep_if_better();
          clear_region();
        }
  }

  // Strict improvements until none is found (or the cap).
  void descend() {
    for (int pass = 0; pass < max_passes; ++pass) {
      ++stats_.passes;
      const std::size_t accepted = stats_.accepted_moves;
      ball_moves();
      domain_moves();
      orientation_moves();
      if (stats_.accepted_moves == accepted) break;
    }
  }

  // Simulated annealing over ball moves: a ball of random radius around a random lost quad is
  // re-grown from one or two random bow ties beside it. Moves that keep the internally paired
  // quads are always taken (so seams can drift until they meet and cancel), worse ones with
  // probability exp(delta / T), T falling linearly to 0. Paired quads never drop below the start.
  // The best pairing met is kept: an undo log leads back to it from the current one.
  // Which moves of the whole annealing a run makes, and where (one run: all of them, everywhere).
  struct AnnealingRun {
    std::size_t total = 0;            // the whole annealing's moves: the temperature falls over these
    std::size_t first = 0, span = 0;  // the run stands for moves first .. first + span of them
    std::size_t moves = 0;            // in this many moves of its own
    std::uint64_t seed = 1;
    const std::vector<Face>* centres = nullptr;  // where balls are centred (null: any face)
    long paired_slack = 0;                       // paired quads may fall this far below the run's start
    bool end_at_best = true;  // else it ends where it is, with the way back to its best in undo_to_best_
  };
  void anneal(const AnnealingRun& run) {
    const std::size_t moves = run.moves;
    best_gain_ = {};
    undo_to_best_.clear();
    if (moves == 0 || (run.centres && run.centres->empty())) return;
    std::mt19937_64 rng(run.seed);
    const std::size_t faces = surface_.number_of_faces();
    long paired_total = 0, inner_total = 0;
    for (Face f : surface_.faces()) paired_total += paired(f) ? 1 : 0;
    inner_total = internally_paired_quads();
    const long paired_floor = paired_total - run.paired_slack;
    long best_inner = inner_total, best_paired = paired_total;
    std::vector<std::pair<Face, Halfedge>> undo;  // changes since the best pairing, in order
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t k = 0; k < moves; ++k) {
      const std::size_t at = run.first + (run.span == moves ? k : k * run.span / moves);
      const double temperature = annealing_start_temperature * double(run.total - at) / double(run.total);
      Face center;
      for (int t = 0; t < 8 && center == Face(); ++t) {
        const Face f = run.centres ? (*run.centres)[rng() % run.centres->size()]
                                   : Face(static_cast<Mesh::size_type>(rng() % faces));
        if (lost(f)) center = f;
      }
      if (center == Face()) continue;
      if (rng() % 3 == 0) {
        // Turn around a run of 1..6 bow ties along the stripe of the lost quad or of a neighbour.
        Halfedge k = mesh_.halfedge(center);
        for (std::uint64_t n = rng() % 5; n > 0; --n) k = mesh_.next(k);
        const Face f = rng() % 5 == 0 || neighbour(k) == Face() ? center : neighbour(k);
        if (!paired(f) || !is_quad_[f.idx()] || !is_quad_[partner(f).idx()]) continue;
        const bool upwards = rng() % 2 == 0;
        std::vector<Halfedge>& run = turned_;
        run.assign(1, up_[f.idx()]);
        for (std::uint64_t n = rng() % 6; n > 0; --n) {
          const Halfedge next = upwards ? step_up(mesh_, run.back()) : step_down(mesh_, run.back());
          if (!present(next) || up_[mesh_.face(next).idx()] != next || !is_quad_[mesh_.face(next).idx()] ||
              !is_quad_[mesh_.face(mesh_.opposite(next)).idx()])
            break;
          run.push_back(next);
        }
        for (Halfedge h : run) add_to_region(mesh_.face(h));
        save_region();
        for (Halfedge h : run) pair(mesh_.opposite(h));
        ++stats_.tried_moves;
        consider(temperature, rng, unit, paired_total, inner_total, paired_floor, best_inner, best_paired, undo);
        clear_region();
        continue;
      }
      ball_around(center, 1 + int(rng() % annealing_max_radius));
      const std::vector<Halfedge>& around = bow_ties_around_region();
      if (around.empty()) {
        clear_region();
        continue;
      }
      save_region();
      const Halfedge first = around[rng() % around.size()];
      if (rng() % 2 == 0)
        regrow_from({first});
      else
        regrow_from({first, around[rng() % around.size()]});
      ++stats_.tried_moves;
      consider(temperature, rng, unit, paired_total, inner_total, paired_floor, best_inner, best_paired, undo);
      clear_region();
    }
    if (!run.end_at_best) {
      best_gain_ = {best_paired - paired_total, best_inner - inner_total};
      undo_to_best_ = std::move(undo);
      return;
    }
    for (auto it = undo.rbegin(); it != undo.rend(); ++it) set_up(it->first, it->second);
    ++move_;
    for (const auto& [f, h] : undo) changed_at_[f.idx()] = move_;
    count_all_credits();
  }

  // The annealing in `parts` parts side by side, in annealing_phases phases (docs/method.md, "The
  // annealing in parts"). The quads are cut into parts by their order along the longest side of
  // the bounding box; a quad is annealed in a phase only when every face at its corners is of its
  // part, so that no move of one part changes or reads a face or a credit that another part's
  // moves change, and the counts are the sum of the parts'. Each part anneals its own copy of the
  // pairing with a random stream of its own (from the seed, the phase and the part), over its
  // share of the phase's moves and temperatures; the copies' quads are then taken back, and the
  // phase's best (every part at the best it met) is kept if it beats the best so far. The cuts
  // move by a share of a part every phase, so that every quad is annealed. What comes out depends
  // on the mesh, the seed and `parts`, not on the threads. Off by default: it loses quads
  // (docs/performance.md, "Time targets, sixth pass").
  void anneal_in_parts(std::size_t moves, std::size_t parts, std::uint64_t seed, std::size_t threads) {
    const std::size_t faces = surface_.number_of_faces();
    if (moves == 0 || faces == 0) return;
    std::vector<std::size_t> rank(faces);
    {
      CGAL::Bbox_3 box;
      for (Vertex v : surface_.vertices()) box += surface_.point(v).bbox();
      int axis = 0;
      for (int a = 1; a < 3; ++a)
        if (box.max(a) - box.min(a) > box.max(axis) - box.min(axis)) axis = a;
      std::vector<double> along(faces, 0.0);
      for (Face f : surface_.faces()) {
        double sum = 0;
        int corners = 0;
        for (Vertex v : surface_.vertices_around_face(surface_.halfedge(f))) {
          sum += surface_.point(v)[axis];
          ++corners;
        }
        along[f.idx()] = sum / corners;
      }
      std::vector<std::size_t> order(faces);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return along[a] < along[b]; });
      for (std::size_t i = 0; i < faces; ++i) rank[order[i]] = i;
    }
    struct Part {
      BowTieUp up;
      std::unique_ptr<GlobalPairing> search;
      std::vector<Face> centres;  // its quads this phase
    };
    std::vector<Part> part(parts);
    std::vector<long> label(faces), corner_label(surface_.number_of_vertices());
    const long paired_floor = paired_quads();
    long best_inner = internally_paired_quads(), best_paired = paired_floor;
    BowTieUp best_state;  // the best met, once better than the start
    for (std::size_t phase = 0; phase < annealing_phases; ++phase) {
      const std::size_t shift = phase * faces / (parts * annealing_phases);
      for (std::size_t f = 0; f < faces; ++f) label[f] = long((rank[f] + shift) % faces * parts / faces);
      std::fill(corner_label.begin(), corner_label.end(), -1);  // -2: faces of two parts there
      for (Face f : surface_.faces())
        for (Vertex v : surface_.vertices_around_face(surface_.halfedge(f))) {
          long& at = corner_label[v.idx()];
          at = at == -1 || at == label[f.idx()] ? label[f.idx()] : -2;
        }
      std::size_t annealed = 0;
      for (Part& p : part) p.centres.clear();
      for (Face f : surface_.faces()) {
        if (!is_quad_[f.idx()]) continue;
        bool inside = true;
        for (const Vertex v : quad_sides(corners_of_quad_, f)) inside = inside && corner_label[v.idx()] >= 0;
        if (!inside) continue;
        part[std::size_t(label[f.idx()])].centres.push_back(f);
        ++annealed;
      }
      const std::size_t first = moves * phase / annealing_phases, span = moves * (phase + 1) / annealing_phases - first;
      const long slack = paired_quads() - paired_floor;
      run_tasks(parts, threads, [&](std::size_t index, std::size_t) {
        Part& p = part[index];
        if (p.centres.empty()) return;
        p.up = up_;
        if (!p.search) p.search = std::make_unique<GlobalPairing>(surface_, p.up);
        p.search->take_part(p.centres);
        const std::uint64_t stream = mixed(seed ^ mixed(1 + phase * parts + index));
        p.search->anneal({.total = moves,
                          .first = first,
                          .span = span,
                          .moves = span * p.centres.size() / annealed,
                          .seed = stream,
                          .centres = &p.centres,
                          .paired_slack = long(std::size_t(slack) * p.centres.size() / annealed),
                          .end_at_best = false});
      });
      ++move_;
      for (const Part& p : part)
        for (Face f : p.centres)
          if (p.up[f.idx()] != up_[f.idx()]) {
            set_up(f, p.up[f.idx()]);
            changed_at_[f.idx()] = move_;
          }
      count_all_credits();
      // The best of the phase: each part at its best (the parts' counts add up).
      long inner = internally_paired_quads(), paired = paired_quads();
      for (const Part& p : part)
        if (p.search && !p.centres.empty()) {
          inner += p.search->best_gain_.internally_paired;
          paired += p.search->best_gain_.paired;
        }
      if (inner > best_inner || (inner == best_inner && paired > best_paired)) {
        best_inner = inner;
        best_paired = paired;
        best_state = up_;
        for (const Part& p : part)
          if (p.search && !p.centres.empty())
            for (auto it = p.search->undo_to_best_.rbegin(); it != p.search->undo_to_best_.rend(); ++it)
              best_state[it->first.idx()] = it->second;
      }
    }
    if (!best_state.empty() && (best_inner > internally_paired_quads() ||
                                (best_inner == internally_paired_quads() && best_paired > paired_quads()))) {
      ++move_;
      for (Face f : surface_.faces())
        if (up_[f.idx()] != best_state[f.idx()]) {
          set_up(f, best_state[f.idx()]);
          changed_at_[f.idx()] = move_;
        }
      count_all_credits();
    }
    for (const Part& p : part)
      if (p.search) {
        stats_.tried_moves += p.search->stats_.tried_moves;
        stats_.accepted_moves += p.search->stats_.accepted_moves;
      }
  }
  // Makes this search (a copy of the pairing) one part of anneal_in_parts: its pairing is taken
  // again, and only the quads of `quads` count as quads.
  void take_part(const std::vector<Face>& quads) {
    for (Face f : surface_.faces()) code_[f.idx()] = code_of(f, up_[f.idx()]);
    count_all_credits();
    std::fill(is_quad_.begin(), is_quad_.end(), 0);
    for (Face f : quads) is_quad_[f.idx()] = 1;
  }
  static std::uint64_t mixed(std::uint64_t x) {  // splitmix64's finaliser
    x += 0x9e3779b97f4a7c15u;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
    return x ^ (x >> 31);
  }

  // The annealing's acceptance of the region's new pairing (else `saved_` is put back).
  template <class Rng, class Unit>
  void consider(double temperature, Rng& rng, Unit& unit, long& paired_total, long& inner_total, long paired_floor,
                long& best_inner, long& best_paired, std::vector<std::pair<Face, Halfedge>>& undo) {
    const Change change = region_change();
    const long delta = change.internally_paired;
    const long paired_after = paired_total + change.paired;
    // Equal moves are taken too: a seam then drifts until it meets another and both cancel.
    if (paired_after >= paired_floor &&
        (delta >= 0 || unit(rng) < std::exp(double(delta) / std::max(temperature, 1e-9)))) {
      keep_recounted_credits();
      ++move_;
      for (std::size_t i = 0; i < region_.size(); ++i) {
        const Face f = region_[i];
        if (up_[f.idx()] == saved_[i]) continue;
        undo.emplace_back(f, saved_[i]);
        changed_at_[f.idx()] = move_;
      }
      paired_total = paired_after;
      inner_total += delta;
      if (inner_total > best_inner || (inner_total == best_inner && paired_total > best_paired)) {
        best_inner = inner_total;
        best_paired = paired_total;
        undo.clear();
        ++stats_.accepted_moves;
      }
      return;
    }
    put_back_region();
  }

  // A bow tie credits the quads below an internal bow tie along its orientation; where stripes
  // were grown from different seeds, turning one bow tie around can credit a quad more.
  void orientation_moves() {
    for (Face f : surface_.faces()) {
      const Halfedge h = up_[f.idx()];
      if (h == Halfedge() || mesh_.face(h) != f || !(lost(f) || lost(partner(f)))) continue;
      add_to_region(f);
      save_region();
      pair(mesh_.opposite(h));
      keep_if_better();
      clear_region();
    }
  }

  // Whether the pairing has a bow tie on the edge of g.
  bool present(Halfedge g) const {
    if (g == Halfedge() || mesh_.is_border(g)) return false;
    const Halfedge u = up_[mesh_.face(g).idx()];
    return u != Halfedge() && mesh_.edge(u) == mesh_.edge(g);
  }

  // Phase domains: connected sets of bow ties that continue one another (up, down, across).
  // Where ball moves leave islands of another phase, an island is a domain of its own.
  std::vector<std::vector<Face>> phase_domains() {
    std::vector<std::vector<Face>> domains;
    std::fill(domain_.begin(), domain_.end(), -1);
    std::vector<Face> stack;
    for (Face f : surface_.faces()) {
      if (!paired(f) || domain_[f.idx()] >= 0) continue;
      const int id = int(domains.size());
      domains.emplace_back();
      domain_[f.idx()] = id;
      stack.assign(1, f);
      while (!stack.empty()) {
        const Face g = stack.back();
        stack.pop_back();
        domains.back().push_back(g);
        const Halfedge h = up_[g.idx()];
        for (Halfedge w : {h, step_up(mesh_, h), step_down(mesh_, h), stripe_left(mesh_, h), stripe_right(mesh_, h)}) {
          if (!present(w)) continue;
          for (Face n : {mesh_.face(w), mesh_.face(mesh_.opposite(w))})
            if (domain_[n.idx()] < 0) {
              domain_[n.idx()] = id;
              stack.push_back(n);
            }
        }
      }
    }
    return domains;
  }

  // Every domain but the largest, with the unpaired quads beside it, re-grown from all the bow
  // ties of one neighbouring domain at a time (which takes that domain's phase across it).
  void domain_moves() {
    std::vector<std::vector<Face>> domains = phase_domains();
    std::vector<std::size_t> order(domains.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return domains[a].size() < domains[b].size(); });
    if (!order.empty()) order.pop_back();
    std::vector<char> changed(domains.size(), 0);
    std::vector<Halfedge> from;
    for (std::size_t r : order) {
      if (changed[r]) continue;
      for (Face f : domains[r]) {
        add_to_region(f);
        for (Halfedge k : mesh_.halfedges_around_face(f))
          if (neighbour(k) != Face() && !paired(neighbour(k))) add_to_region(neighbour(k));
      }
      const std::vector<Halfedge>& around = bow_ties_around_region();
      std::vector<int> neighbours;
      for (Halfedge h : around) neighbours.push_back(domain_[mesh_.face(h).idx()]);
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      save_region();
      for (int d : neighbours) {
        if (d < 0 || std::size_t(d) == r || changed[d]) continue;
        from.clear();
        for (Halfedge h : around)
          if (domain_[mesh_.face(h).idx()] == d) from.push_back(h);
        regrow_from(from.begin(), from.end());
        if (keep_if_better()) {
          changed[r] = changed[d] = 1;
          break;
        }
      }
      clear_region();
    }
  }

  const Mesh& surface_;
  const FlatConnectivity mesh_;  // the walks' connectivity
  BowTieUp& up_;
  GlobalPairingStats stats_;
  std::vector<char> is_quad_, in_region_, may_carry_;
  // Per quad, in the order of its halfedges from halfedge(f): the faces across its sides (null at
  // the border) and the sides' targets; the loops over a region's quads read these instead of
  // walking each face's halfedges.
  std::vector<Face> across_;
  std::vector<Vertex> corners_of_quad_;
  std::vector<char> open_;           // per face: in the region and unpaired (region faces are quads)
  std::vector<char> between_quads_;  // per halfedge: its edge joins two distinct quads
  std::vector<int> domain_;          // per face, as phase_domains() last labelled them
  std::vector<Face> region_, ring_, next_ring_;
  std::vector<Halfedge> saved_, turned_, around_, stripe_;
  HalfedgeQueue seeds_;
  std::vector<Halfedge> corners_of_;        // four per vertex that may carry, in incoming_ccw's order
  std::vector<Face> corner_faces_;          // their faces
  std::vector<unsigned char> corner_rows_;  // 9 x the corner's place in its face: a row of seen_from_corner
  std::vector<unsigned char> code_;         // per face, code_of its bow tie
  const unsigned char* grid_sites_ = grid_sites().data();
  std::vector<unsigned char> slot_in_star_;  // per quad and corner, as across_: the face's place in the corner's star
  std::vector<unsigned char> position_;      // per halfedge, its place in its face from halfedge(f)
                                             // may_carry_ 2: a vertex like_a_grid, whose credit the grid's table gives
  std::vector<std::size_t> first_corner_;    // per vertex, its first in corners_of_
  std::vector<unsigned char> site_;          // per vertex, fresh_site of the current pairing
  std::vector<std::pair<Vertex, unsigned char>> recounted_;  // credits a move changed, until it is kept
  std::vector<std::size_t> changed_at_, tried_at_;           // move counter when a face changed / a ball was tried
  std::size_t move_ = 0;
  Change best_gain_;  // anneal() without end_at_best: how much better its best was than where it ended
  std::vector<std::pair<Face, Halfedge>> undo_to_best_;
  std::vector<Face> strip_, back_;  // walk_strip's strip, and one side of it while walking
  std::vector<Halfedge> crossing_, back_entered_, new_pairs_;
  std::vector<unsigned> strip_seen_;  // per face, strip_stamp_ when walk_strip met it
  unsigned strip_stamp_ = 0;
  std::vector<unsigned> vertex_stamp_, edge_stamp_;
  unsigned stamp_ = 0;
};

}  // namespace

int internal_bow_tie_credit(const Mesh& mesh, const BowTieUp& up, Vertex v, std::vector<Halfedge>& corners) {
  // The same tests as find_internal_bow_tie_sites, at one vertex.
  incoming_ccw(mesh, v, corners);
  if (corners.size() != 4 || mesh.is_border(v)) return 0;  // interior, valence 4
  return credit_from_corners(mesh, up, v, corners.data());
}

KeptCounts kept_counts(const Mesh& mesh, const BowTieUp& up) {
  BowTieUp copy = up;
  return GlobalPairing(mesh, copy).kept_counts();
}

GlobalPairingStats improve_pairing_globally(const Mesh& mesh, BowTieUp& up, const std::vector<BowTieUp>& proposals,
                                            const GlobalPairingOptions& options) {
  // A start: a pairing and the search that improves it in place.
  struct Start {
    explicit Start(const Mesh& mesh, BowTieUp pairing)
        : up(std::move(pairing)), search(std::make_unique<GlobalPairing>(mesh, up)) {}
    BowTieUp up;
    std::unique_ptr<GlobalPairing> search;
  };
  GlobalPairingStats stats;
  auto add_stats = [&stats](const GlobalPairingStats& now, const GlobalPairingStats& before) {
    stats.passes += now.passes - before.passes;
    stats.tried_moves += now.tried_moves - before.tried_moves;
    stats.accepted_moves += now.accepted_moves - before.accepted_moves;
  };
  auto first = std::make_unique<Start>(mesh, up);
  const long floor_paired = first->search->paired_quads(), floor_inner = first->search->internally_paired_quads();
  // Other starts: the proposals that internally pair more quads than `up` (which was chosen for
  // its paired quads first), the most first, distinct.
  std::vector<std::pair<long, std::size_t>> ranked;  // (-internally paired quads, proposal)
  if (options.starts > 1)
    for (std::size_t i = 0; i < proposals.size(); ++i)
      if (const long inner = first->search->internally_paired_quads_of(proposals[i]); inner > floor_inner)
        ranked.emplace_back(-inner, i);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::size_t> taken;  // the other starts, distinct
  for (const auto& entry : ranked) {
    const std::size_t i = entry.second;  // not a structured binding: clang 14 cannot capture one
    if (taken.size() + 1 >= options.starts) break;
    if (std::any_of(taken.begin(), taken.end(), [&](std::size_t j) { return proposals[j] == proposals[i]; })) continue;
    taken.push_back(i);
  }

  // The strict searches, each start on its own (concurrently): from the first with the fusion, from
  // each other one without it (which would pull it towards the restarts, `up` among them). Those
  // that lose a count of `up` are dropped.
  const std::size_t threads = thread_count(options.threads);
  std::vector<std::unique_ptr<Start>> strict(taken.size());
  std::vector<GlobalPairingStats> strict_stats(taken.size());
  run_tasks(1 + taken.size(), threads, [&](std::size_t task, std::size_t) {
    if (task == 0) {
      first->search->improve_strictly(proposals);
      return;
    }
    auto start = std::make_unique<Start>(mesh, proposals[taken[task - 1]]);
    start->search->improve_strictly({});
    strict_stats[task - 1] = start->search->stats();
    if (start->search->paired_quads() >= floor_paired && start->search->internally_paired_quads() >= floor_inner)
      strict[task - 1] = std::move(start);
  });
  add_stats(first->search->stats(), {});
  for (const GlobalPairingStats& start_stats : strict_stats) add_stats(start_stats, {});
  // In their order: the best one that does better than the first start's is kept
  // (options.anneal_every_start: every one).
  std::unique_ptr<Start> other;
  std::vector<std::unique_ptr<Start>> others;
  for (std::unique_ptr<Start>& start : strict) {
    if (!start) continue;
    if (options.anneal_every_start)
      others.push_back(std::move(start));
    else if (start->search->better_than(*first->search) && (!other || start->search->better_than(*other->search)))
      other = std::move(start);
  }
  strict.clear();
  if (other) others.push_back(std::move(other));
  // All anneal (concurrently), the first start exactly as it would alone: the result is never
  // below that. Then compared in order.
  std::vector<GlobalPairingStats> before(1 + others.size());
  run_tasks(1 + others.size(), threads, [&](std::size_t task, std::size_t) {
    Start& start = task == 0 ? *first : *others[task - 1];
    before[task] = start.search->stats();
    start.search->anneal_and_descend(options);
  });
  add_stats(first->search->stats(), before[0]);
  for (std::size_t i = 0; i < others.size(); ++i) {
    add_stats(others[i]->search->stats(), before[i + 1]);
    if (others[i]->search->better_than(*first->search)) first.swap(others[i]);
  }
  up = std::move(first->up);
  return stats;
}

}  // namespace auxmesh::internal
