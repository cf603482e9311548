// Exact 2D construction of a sheet's material. Rather than a union of one rectangle per strut,
// the material is the outline minus one opening per cell: the openings are pairwise disjoint
// (a strut separates them), so they go into a polygon set without any Boolean work, and one
// difference with the outline gives the whole region. The result is the same as the union of
// the struts with mitred joints.
#include "core/sheet_region.h"

#include "core/errors.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Straight_skeleton_builder_2.h>
#include <CGAL/arrange_offset_polygons_2.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/create_offset_polygons_2.h>

#include <algorithm>
#include <list>
#include <sstream>

namespace auxmesh {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EPolygon = CGAL::Polygon_2<EK>;
using EPwh = CGAL::Polygon_with_holes_2<EK>;
using EPolygonSet = CGAL::Polygon_set_2<EK>;
using IPolygon = CGAL::Polygon_2<IK>;
using IPwh = CGAL::Polygon_with_holes_2<IK>;

IPolygon to_cgal(const Ring& ring) {
  IPolygon polygon;
  for (const Point2& p : ring) polygon.push_back({p.x, p.y});
  return polygon;
}

IPwh to_cgal(const PolygonWithHoles& plain) {
  IPwh polygon(to_cgal(plain.outer));
  for (const Ring& hole : plain.holes) polygon.add_hole(to_cgal(hole));
  return polygon;
}

EPolygon to_exact(const IPolygon& polygon) {
  EPolygon exact;
  for (const auto& p : polygon.vertices()) exact.push_back({p.x(), p.y()});
  return exact;
}

EPwh to_exact(const IPwh& polygon) {
  EPwh exact(to_exact(polygon.outer_boundary()));
  for (const IPolygon& hole : polygon.holes()) exact.add_hole(to_exact(hole));
  return exact;
}

template <class Polygon>
Ring to_ring(const Polygon& polygon) {
  Ring ring;
  for (const auto& p : polygon.vertices()) {
    Point2 q{CGAL::to_double(p.x()), CGAL::to_double(p.y())};
    if (ring.empty() || !(ring.back() == q)) ring.push_back(q);
  }
  while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
  return ring;
}

template <class Pwh>
PolygonWithHoles to_plain(const Pwh& polygon) {
  PolygonWithHoles plain{to_ring(polygon.outer_boundary()), {}};
  for (const auto& hole : polygon.holes()) plain.holes.push_back(to_ring(hole));
  return plain;
}

// Mitred interior offset (straight skeleton) by distance; empty when nothing is left.
// Throws TopologyError when the skeleton cannot be built (an invalid input polygon).
std::vector<IPwh> shrink(const IPwh& polygon, double distance, const char* what) {
  using Skeleton = CGAL::Straight_skeleton_2<IK>;
  using Builder = CGAL::Straight_skeleton_builder_2<CGAL::Straight_skeleton_builder_traits_2<IK>, Skeleton>;
  Builder builder{boost::optional<double>(distance)};  // partial: only up to the offset time
  builder.enter_contour(polygon.outer_boundary().vertices_begin(), polygon.outer_boundary().vertices_end());
  for (const IPolygon& hole : polygon.holes()) builder.enter_contour(hole.vertices_begin(), hole.vertices_end());
  boost::shared_ptr<Skeleton> skeleton = builder.construct_skeleton();
  if (!skeleton) {
    std::ostringstream text;
    text << "sheet: the straight skeleton of " << what << " near (" << polygon.outer_boundary()[0]
         << ") failed";
    throw TopologyError(text.str());
  }
  auto contours = CGAL::create_offset_polygons_2<IPolygon>(distance, *skeleton);
  std::vector<IPwh> pieces;
  for (const auto& piece : CGAL::arrange_offset_polygons_2<IPwh>(contours)) pieces.push_back(*piece);
  return pieces;
}

EK::FT exact_area(const EPwh& polygon) {
  EK::FT sum = polygon.outer_boundary().area();
  for (const auto& hole : polygon.holes()) sum += hole.area();  // holes are clockwise: negative
  return sum;
}

std::vector<EPwh> clip(const EPolygon& polygon, const std::vector<EPwh>& region) {
  std::vector<EPwh> pieces;
  for (const EPwh& piece : region) CGAL::intersection(polygon, piece, std::back_inserter(pieces));
  return pieces;
}

EK::FT overlap_area(const EPolygon& polygon, const std::vector<EPwh>& region) {
  EK::FT sum = 0;
  for (const EPwh& piece : clip(polygon, region)) sum += exact_area(piece);
  return sum;
}

enum class Side : std::uint8_t { inside, outside, contact };

using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 2, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

bool strictly_in(const IPolygon& ring, const IK::Point_2& p) { return ring.bounded_side(p) == CGAL::ON_BOUNDED_SIDE; }

// Where each polygon lies against a region: strictly inside, strictly outside, or meeting its
// boundary, which includes a ring of the region lying inside the polygon (then only an exact
// Boolean tells). One box intersection pass for all polygons and segments, one for all rings.
std::vector<Side> classify(const std::vector<IPolygon>& polygons, const std::vector<IPwh>& region) {
  std::vector<const IPolygon*> rings;
  for (const IPwh& piece : region) {
    rings.push_back(&piece.outer_boundary());
    for (const IPolygon& hole : piece.holes()) rings.push_back(&hole);
  }
  std::vector<IK::Segment_2> boundary;
  for (const IPolygon* ring : rings)
    for (const auto& e : ring->edges()) boundary.push_back(e);
  std::vector<Box> polygon_boxes, boundary_boxes, ring_boxes;
  for (std::size_t i = 0; i < polygons.size(); ++i) polygon_boxes.emplace_back(polygons[i].bbox(), i);
  for (std::size_t i = 0; i < boundary.size(); ++i) boundary_boxes.emplace_back(boundary[i].bbox(), i);
  for (std::size_t i = 0; i < rings.size(); ++i) ring_boxes.emplace_back(rings[i]->bbox(), i);
  std::vector<bool> contact(polygons.size(), false);
  CGAL::box_intersection_d(polygon_boxes.begin(), polygon_boxes.end(), boundary_boxes.begin(),
                           boundary_boxes.end(), [&](const Box& p, const Box& s) {
                             if (contact[p.handle()]) return;
                             for (const auto& e : polygons[p.handle()].edges())
                               if (CGAL::do_intersect(e, boundary[s.handle()])) contact[p.handle()] = true;
                           });
  // A ring that does not meet a polygon's edges is inside it or outside it as a whole.
  CGAL::box_intersection_d(polygon_boxes.begin(), polygon_boxes.end(), ring_boxes.begin(), ring_boxes.end(),
                           [&](const Box& p, const Box& r) {
                             if (!contact[p.handle()] && strictly_in(polygons[p.handle()], (*rings[r.handle()])[0]))
                               contact[p.handle()] = true;
                           });
  std::vector<Side> sides(polygons.size(), Side::outside);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    if (contact[i]) {
      sides[i] = Side::contact;
      continue;
    }
    const IK::Point_2& p = polygons[i][0];  // no contact: one vertex tells for the whole polygon
    for (const IPwh& piece : region) {
      if (!strictly_in(piece.outer_boundary(), p)) continue;
      if (std::none_of(piece.holes().begin(), piece.holes().end(),
                       [&](const IPolygon& hole) { return strictly_in(hole, p); }))
        sides[i] = Side::inside;
    }
  }
  return sides;
}

class RegionBuilder {
 public:
  RegionBuilder(const PolygonWithHoles& outline, const std::vector<SheetCell>& cells,
                const SheetRegionOptions& options)
      : outline_(to_cgal(outline)), cells_(cells), options_(options) {}

  SheetRegion build() {
    double border = options_.border_mm;
    inner_ = border > 0 ? shrink(outline_, border, "the outline") : std::vector<IPwh>{outline_};
    std::vector<IPwh> centre = border > 0 ? shrink(outline_, border / 2, "the outline") : inner_;
    for (const IPwh& piece : inner_) exact_inner_.push_back(to_exact(piece));
    for (const SheetCell& cell : cells_) cell_polygons_.push_back(to_cgal(cell.ring));

    place_cells(centre);
    collect_openings();
    if (result_.openings == 0) {
      std::ostringstream text;
      text << "--strut-width " << options_.strut_width_mm
           << " mm: the struts close every cell opening; use narrower struts or larger cells";
      throw InvalidInputError(text.str());
    }
    subtract_openings();
    return std::move(result_);
  }

 private:
  void place_cells(const std::vector<IPwh>& centre) {
    std::vector<Side> in_centre = classify(cell_polygons_, centre);
    std::vector<Side> in_outline = classify(cell_polygons_, {outline_});
    std::vector<EPwh> exact_centre, exact_outline{to_exact(outline_)};
    for (const IPwh& piece : centre) exact_centre.push_back(to_exact(piece));
    result_.placement.assign(cells_.size(), CellPlacement::cut);
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      EPolygon cell = in_centre[i] == Side::contact || in_outline[i] == Side::contact
                          ? to_exact(cell_polygons_[i])
                          : EPolygon();
      if (in_centre[i] == Side::inside ||
          (in_centre[i] == Side::contact && overlap_area(cell, exact_centre) == cell.area()))
        result_.placement[i] = CellPlacement::complete;
      else if (in_outline[i] == Side::outside ||
               (in_outline[i] == Side::contact && overlap_area(cell, exact_outline) == 0))
        result_.placement[i] = CellPlacement::outside;
    }
  }

  // Openings of all cells that reach into the outline, whole where they lie inside the border
  // and clipped to it where they cross it.
  void collect_openings() {
    std::vector<IPolygon> openings;
    std::vector<std::size_t> opening_cell;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (result_.placement[i] == CellPlacement::outside) continue;
      std::vector<IPwh> pieces = shrink(IPwh(cell_polygons_[i]), options_.strut_width_mm / 2, "a cell");
      if (pieces.empty() && result_.placement[i] == CellPlacement::complete) ++result_.closed_cells;
      for (const IPwh& piece : pieces) {
        openings.push_back(piece.outer_boundary());  // a shrunk simple polygon has no holes
        opening_cell.push_back(i);
      }
    }
    std::vector<Side> sides = classify(openings, inner_);
    for (std::size_t k = 0; k < openings.size(); ++k) {
      bool split_cell = (k > 0 && opening_cell[k - 1] == opening_cell[k]) ||
                        (k + 1 < openings.size() && opening_cell[k + 1] == opening_cell[k]);
      if (sides[k] == Side::inside && !split_cell) {
        whole_openings_.push_back(to_exact(openings[k]));
        ++result_.openings;
      } else if (sides[k] != Side::outside) {
        // A cell whose waist the struts close has two openings that may touch at a point:
        // they go through the exact union as well.
        for (EPwh& piece : clip(to_exact(openings[k]), exact_inner_)) add_cut_opening(std::move(piece));
      }
    }
  }

  void add_cut_opening(EPwh piece) {
    if (shrink(IPwh(to_cgal(to_ring(piece.outer_boundary()))), options_.strut_width_mm / 2,
               "a cut opening")
            .empty()) {
      ++result_.filled_openings;  // narrower than a strut: filled rather than left as a slit
      return;
    }
    cut_openings_.push_back(std::move(piece));
    ++result_.openings;
  }

  void subtract_openings() {
    EPolygonSet openings;
    openings.insert(whole_openings_.begin(), whole_openings_.end());  // pairwise disjoint
    if (!cut_openings_.empty()) openings.join(cut_openings_.begin(), cut_openings_.end());
    EPolygonSet material(to_exact(outline_));
    material.difference(openings);
    std::vector<EPwh> pieces;
    material.polygons_with_holes(std::back_inserter(pieces));
    if (pieces.empty()) throw TopologyError("sheet: no material is left inside the outline");
    auto main_piece = std::max_element(pieces.begin(), pieces.end(), [](const EPwh& a, const EPwh& b) {
      return exact_area(a) < exact_area(b);
    });
    result_.removed_pieces = pieces.size() - 1;
    result_.region = {to_plain(*main_piece)};
    // Openings that merged with a hole of the outline (no border) are no longer counted.
    result_.openings = std::max(main_piece->number_of_holes(), outline_.number_of_holes()) -
                       outline_.number_of_holes();
    result_.outline_area_mm2 = area(to_plain(outline_));
    result_.material_area_mm2 = area(result_.region);
  }

  IPwh outline_;
  const std::vector<SheetCell>& cells_;
  const SheetRegionOptions& options_;
  std::vector<IPwh> inner_;  // outline shrunk by the border: openings stay inside it
  std::vector<EPwh> exact_inner_;
  std::vector<IPolygon> cell_polygons_;
  std::vector<EPolygon> whole_openings_;
  std::vector<EPwh> cut_openings_;
  SheetRegion result_;
};

}  // namespace

SheetRegion build_sheet_region(const PolygonWithHoles& outline, const std::vector<SheetCell>& cells,
                               const SheetRegionOptions& options) {
  if (!(options.strut_width_mm > 0)) throw InvalidInputError("--strut-width must be a positive length in mm");
  if (options.border_mm < 0 || (options.border_mm > 0 && options.border_mm < options.strut_width_mm)) {
    std::ostringstream text;
    text << "--border " << options.border_mm << " mm: must be 0 (no border) or at least --strut-width ("
         << options.strut_width_mm << " mm)";
    throw InvalidInputError(text.str());
  }
  return RegionBuilder(outline, cells, options).build();
}

}  // namespace auxmesh
