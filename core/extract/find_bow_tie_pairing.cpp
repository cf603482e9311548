// The pairing search of the paper's Algorithm 3.1 (SEARCH, FINDBOWTIES,
// GETOPPOSITESIDENEIGHBOR, FINDINTERNALBOWTIES), iterative and linear in the number of quads
// per restart.
//
// A bow tie is stored as its shared halfedge h, oriented "up" along its stripe, in its first
// face q = face(h); its second face is r = face(opposite(h)). With q = (a, b, c, d), h = a->b:
// the next bow tie up the stripe starts across q's side edge b->c, the one down across d->a,
// and the neighbouring stripes lie across q's opposite edge c->d and r's opposite edge.
#include "core/extract/find_bow_tie_pairing.h"
#include "core/extract/internal/bow_tie_corners.h"
#include "core/extract/internal/global_pairing.h"
#include "core/extract/internal/internally_paired_upper_bound.h"
#include "core/extract/internal/parallel_tasks.h"
#include "core/extract/internal/stripe_walk.h"
#include "core/mesh/errors.h"

#include <algorithm>
#include <atomic>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <utility>

namespace auxmesh {
namespace {

using internal::BowTieUp;

class PairingSearch {
 public:
  explicit PairingSearch(const Mesh& mesh) : mesh_(mesh), up_(mesh.number_of_faces()) {}

  // One run of SEARCH from the bow tie with shared halfedge `start`.
  void run(Halfedge start) {
    std::fill(up_.begin(), up_.end(), Halfedge());
    paired_quads_ = 0;
    find_bow_ties(start);
    // Quads left over: an unpaired quad whose only paired neighbour is Q starts a stripe with
    // the quad on its far side (GETOPPOSITESIDENEIGHBOR).
    for (Face q : mesh_.faces()) {
      if (!is_paired(q)) continue;
      for (Halfedge h : CGAL::halfedges_around_face(mesh_.halfedge(q), mesh_)) {
        const Halfedge into_neighbour = mesh_.opposite(h);
        if (mesh_.is_border(into_neighbour)) continue;
        const Face nq = mesh_.face(into_neighbour);
        if (is_paired(nq) || !is_quad(nq) || paired_neighbours(nq) != 1) continue;
        const Halfedge far_side = mesh_.next(mesh_.next(into_neighbour));
        if (can_pair(far_side)) {
          find_bow_ties(far_side);
          break;
        }
      }
    }
  }

  const BowTieUp& up() const { return up_; }
  std::size_t paired_quads() const { return paired_quads_; }

  // A halfedge of `f` shared with `g`, or a null halfedge.
  Halfedge shared_halfedge(Face f, Face g) const {
    for (Halfedge h : CGAL::halfedges_around_face(mesh_.halfedge(f), mesh_))
      if (!mesh_.is_border(mesh_.opposite(h)) && mesh_.face(mesh_.opposite(h)) == g) return h;
    return Halfedge();
  }

  bool can_pair(Halfedge h) const {
    if (h == Halfedge() || mesh_.is_border(h) || mesh_.is_border(mesh_.opposite(h))) return false;
    const Face q = mesh_.face(h), r = mesh_.face(mesh_.opposite(h));
    return q != r && is_quad(q) && is_quad(r) && !is_paired(q) && !is_paired(r);
  }

 private:
  bool is_paired(Face f) const { return up_[f.idx()] != Halfedge(); }
  bool is_quad(Face f) const { return mesh_.degree(f) == 4; }

  int paired_neighbours(Face f) const {
    int count = 0;
    for (Halfedge h : CGAL::halfedges_around_face(mesh_.halfedge(f), mesh_)) {
      const Halfedge o = mesh_.opposite(h);
      if (!mesh_.is_border(o) && is_paired(mesh_.face(o))) ++count;
    }
    return count;
  }

  void pair(Halfedge h) {
    up_[mesh_.face(h).idx()] = h;
    up_[mesh_.face(mesh_.opposite(h)).idx()] = h;
    paired_quads_ += 2;
  }

  // FINDBOWTIES from one seed (internal/stripe_walk.h).
  void find_bow_ties(Halfedge seed) {
    std::deque<Halfedge> seeds{seed};
    internal::grow_stripes(
        mesh_, seeds, [this](Halfedge h) { return can_pair(h); }, [this](Halfedge h) { pair(h); });
  }

  const Mesh& mesh_;
  BowTieUp up_;
  std::size_t paired_quads_ = 0;
};

std::size_t internally_paired(const std::vector<internal::InternalBowTieSite>& sites) {
  std::size_t count = 0;
  for (const auto& site : sites)
    for (Face f : site.below) count += f != Face() ? 1 : 0;
  return count;
}

Face face_at(const Mesh& mesh, std::size_t index, const char* field) {
  if (index >= mesh.number_of_faces())
    throw InvalidOptionError(field, "`" + std::string(field) + "` " + std::to_string(index) +
                                        " does not exist (the mesh has " + std::to_string(mesh.number_of_faces()) +
                                        " faces)");
  return Face(static_cast<Mesh::size_type>(index));
}

}  // namespace

const char* to_string(PairingMethod method) { return method == PairingMethod::greedy ? "greedy" : "global"; }

Pairing find_bow_tie_pairing(Mesh& quads, const PairingOptions& options) {
  Pairing pairing = find_bow_tie_pairing(std::as_const(quads), options);
  // Leave the kept pairing in the mesh's property maps.
  auto id = quads.add_property_map<Face, int>(prop::bow_tie_id, -1).first;
  auto up = quads.add_property_map<Face, Halfedge>(prop::bow_tie_up, Halfedge()).first;
  auto inner = quads.add_property_map<Face, bool>(prop::internally_paired, false).first;
  for (Face f : quads.faces()) {
    id[f] = pairing.bow_tie(f);
    up[f] = pairing.up(f);
    inner[f] = pairing.internally_paired(f);
  }
  return pairing;
}

Pairing find_bow_tie_pairing(const Mesh& quads, const PairingOptions& options) {
  if (options.restarts < 1) throw InvalidOptionError("restarts", "`restarts` must be at least 1");
  if (options.starts < 1) throw InvalidOptionError("starts", "`starts` must be at least 1");
  if (options.pair_face && !options.start_face) throw InvalidOptionError("pair_face", "`pair_face` needs `start_face`");
  PairingSearch search(quads);
  std::mt19937_64 rng(options.seed);
  const std::size_t face_count = quads.number_of_faces();

  // The first start is the user's (start face, pair face) when given; the rest are random.
  Halfedge user_start;
  if (options.start_face) {
    const Face start = face_at(quads, *options.start_face, "start_face");
    if (quads.degree(start) != 4)
      throw InvalidOptionError("start_face", "`start_face` " + std::to_string(*options.start_face) + " is not a quad");
    if (options.pair_face) {
      const Face pair = face_at(quads, *options.pair_face, "pair_face");
      user_start = search.shared_halfedge(start, pair);
      if (user_start == Halfedge())
        throw InvalidOptionError("pair_face", "`pair_face` " + std::to_string(*options.pair_face) +
                                                  " is not an edge neighbour of `start_face` " +
                                                  std::to_string(*options.start_face));
    } else {
      const Halfedge first = quads.halfedge(start);
      Halfedge h = first;
      for (std::uint64_t k = rng() % 4; k > 0; --k) h = quads.next(h);
      for (int k = 0; k < 4 && !search.can_pair(h); ++k) h = quads.next(h);
      user_start = search.can_pair(h) ? h : first;
    }
  }

  // Every restart's start, drawn in order from the one stream, so that they do not depend on how
  // the restarts then run.
  std::vector<Halfedge> restart_starts;
  for (int run = 0; run < options.restarts && face_count > 0; ++run) {
    Halfedge start = run == 0 ? user_start : Halfedge();
    if (start == Halfedge()) {
      // A random quad and a random neighbour (mod: the same on every platform, unlike
      // std::uniform_int_distribution).
      const Face f(static_cast<Mesh::size_type>(rng() % face_count));
      Halfedge h = quads.halfedge(f);
      for (std::uint64_t k = rng() % 4; k > 0; --k) h = quads.next(h);
      start = h;
    }
    restart_starts.push_back(start);
  }

  PairingResult best;
  best.quads = 0;
  for (Face f : quads.faces()) best.quads += quads.degree(f) == 4 ? 1 : 0;
  const std::size_t threads = internal::thread_count(options.threads);
  std::vector<BowTieUp> runs;  // every restart's pairing, proposals for the global pairing
  if (options.method == PairingMethod::global) runs.resize(restart_starts.size());
  const internal::InternalBowTieSiteFinder site_finder(quads);
  // The restarts on `threads` threads, each keeping the best it ran: the most paired quads, then
  // the most internally paired, then the earliest (in order, a later restart was kept only when
  // strictly better). Once a restart internally pairs every quad, no later one can be kept and
  // the global pairing can accept no move (each must raise a count): later ones are skipped, and
  // the earliest such restart is the result. The first runs alone, so that a regular torus runs
  // one restart whatever the threads.
  struct Kept {
    int run = -1;
    std::size_t paired = 0, inner = 0;
    BowTieUp up;
    std::vector<internal::InternalBowTieSite> sites;
    bool over(const Kept& other) const {
      if (other.run < 0) return true;
      if (paired != other.paired) return paired > other.paired;
      if (inner != other.inner) return inner > other.inner;
      return run < other.run;
    }
  };
  struct Worker {
    std::unique_ptr<PairingSearch> search;
    std::vector<internal::InternalBowTieSite> sites;
    Kept kept;
  };
  std::vector<Worker> workers(std::max<std::size_t>(1, std::min(threads, restart_starts.size())));
  std::atomic<std::size_t> all_internal{restart_starts.size()};  // the earliest such restart so far
  auto run_restart = [&](std::size_t run, std::size_t worker_index) {
    if (run > all_internal.load()) return;
    Worker& worker = workers[worker_index];
    if (!worker.search) worker.search = std::make_unique<PairingSearch>(quads);
    PairingSearch& search = *worker.search;
    search.run(restart_starts[run]);
    if (!runs.empty()) runs[run] = search.up();
    site_finder.find(search.up(), worker.sites);
    Kept candidate;
    candidate.run = int(run);
    candidate.paired = search.paired_quads();
    candidate.inner = internally_paired(worker.sites);
    if (!candidate.over(worker.kept)) return;
    candidate.up = search.up();
    candidate.sites = worker.sites;
    worker.kept = std::move(candidate);
    if (worker.kept.inner == best.quads)
      for (std::size_t seen = all_internal.load(); run < seen && !all_internal.compare_exchange_weak(seen, run);) {
      }
  };
  if (!restart_starts.empty()) run_restart(0, 0);
  if (all_internal.load() != 0 && restart_starts.size() > 1)
    internal::run_tasks(restart_starts.size() - 1, threads,
                        [&](std::size_t i, std::size_t worker) { run_restart(i + 1, worker); });
  Kept kept;
  for (Worker& worker : workers)
    if (worker.kept.run >= 0 && worker.kept.over(kept)) kept = std::move(worker.kept);
  workers.clear();
  if (kept.run < 0) kept.up.assign(face_count, Halfedge());  // no faces
  BowTieUp best_up = std::move(kept.up);
  std::vector<internal::InternalBowTieSite> best_sites = std::move(kept.sites), sites;
  best.paired_quads = kept.paired;
  best.internally_paired_quads = kept.inner;
  best.bow_ties = kept.paired / 2;
  best.internal_bow_ties = best_sites.size();
  best.best_restart = std::max(kept.run, 0);
  best.restarts = options.restarts;
  best.seed = options.seed;
  best.starts = options.starts;
  best.method = options.method;
  best.greedy_paired_quads = best.paired_quads;
  best.greedy_internally_paired_quads = best.internally_paired_quads;

  // The upper bound beside the global pairing (it starts from the greedy result, which neither changes).
  const bool improve =
      options.method == PairingMethod::global && face_count > 0 && best.internally_paired_quads < best.quads;
  BowTieUp improved;
  internal::GlobalPairingStats stats;
  // (The global pairing, the longer task, is task 0, which the calling thread usually takes first:
  // run_tasks hands tasks out in order, not to a fixed thread. Which thread runs it changes nothing.)
  internal::run_tasks(improve ? 2 : 1, threads, [&](std::size_t task, std::size_t) {
    if (task == 1 || !improve) {
      best.internally_paired_upper_bound = internal::internally_paired_upper_bound(quads, best_up);
      return;
    }
    improved = best_up;
    stats = internal::improve_pairing_globally(quads, improved, runs,
                                               {.seed = options.seed, .starts = options.starts, .threads = threads});
  });

  if (improve) {
    // Counted again by the same code as the greedy result: the improvement is kept only if it
    // is one by that count too, so global is never below greedy whatever the local search did.
    site_finder.find(improved, sites);
    std::size_t paired = 0;
    for (Face f : quads.faces()) paired += improved[f.idx()] != Halfedge() ? 1 : 0;
    const std::size_t inner = internally_paired(sites);
    if (paired >= best.paired_quads && inner >= best.internally_paired_quads) {
      best.paired_quads = paired;
      best.internally_paired_quads = inner;
      best.bow_ties = paired / 2;
      best.internal_bow_ties = sites.size();
      best.global_moves = stats.accepted_moves;
      best_up = std::move(improved);
      best_sites = std::move(sites);
    }
  }

  Pairing pairing(quads, best);
  pairing.bow_tie_.assign(face_count, -1);
  pairing.internally_paired_.assign(face_count, 0);
  int next_id = 0;
  for (Face f : quads.faces()) {
    const Halfedge h = best_up[f.idx()];
    if (h == Halfedge() || quads.face(h) != f) continue;
    pairing.bow_tie_[f.idx()] = pairing.bow_tie_[quads.face(quads.opposite(h)).idx()] = next_id++;
  }
  for (const auto& site : best_sites)
    for (Face f : site.below)
      if (f != Face()) pairing.internally_paired_[f.idx()] = 1;
  pairing.up_ = std::move(best_up);
  pairing.internal_bow_tie_sites_ = std::move(best_sites);
  return pairing;
}

}  // namespace auxmesh
