// Checks that make each test read like its claim: refusals and their messages, printable
// solids (checked exactly here, and by admesh and PrusaSlicer when they are installed), and the
// invariants a bow tie mesh must keep.
#pragma once

#include "core/mesh/errors.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/solid_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace auxmesh::test {

// Runs action, expects an Exception whose message contains every fragment, returns the message.
template <class Exception = InvalidInputError>
std::string expect_refused(const std::function<void()>& action, std::initializer_list<std::string_view> fragments) {
  try {
    action();
  } catch (const Exception& error) {
    const std::string message = error.what();
    for (const std::string_view fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' is missing in: " << message;
    return message;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "wrong exception type: " << error.what();
    return {};
  }
  ADD_FAILURE() << "nothing was thrown";
  return {};
}

// Triangles, closed, manifold, not self-intersecting, bounding a positive volume, outward.
void expect_printable(const SolidCheck& check);

// The solid checked again here (independently of what built it reported): printable, and in
// `components` parts when given. Returns the check.
SolidCheck expect_valid_solid(const Mesh& solid, std::optional<std::size_t> components = std::nullopt);

// When admesh is installed: `admesh FILE` (an STL) succeeds, finds `parts` parts and nothing to
// repair (no disconnected or degenerate facets, no edges fixed, no facets removed or reversed,
// no backwards edges). Returns its output, or nothing when admesh is not installed.
std::optional<std::string> expect_admesh_finds_nothing_to_repair(const std::filesystem::path& stl, std::size_t parts);

// When PrusaSlicer is installed: `prusa-slicer --info FILE` succeeds, says "manifold = yes" and
// reports no repair (edges fixed, facets removed or reversed, backwards edges: absent or 0).
// Returns its output, or nothing when PrusaSlicer is not installed.
std::optional<std::string> expect_prusa_slicer_finds_a_manifold(const std::filesystem::path& file);

// Checks that `after` has the components, boundary loops and Euler characteristic of `before`
// (what extraction and remeshing keep).
void expect_same_topology(const Mesh& before, const Mesh& after);

// Checks: valid polygon mesh, same components, boundary loops and Euler characteristic as
// `input`, no face of (near) zero area, every face oriented like the input surface nearby.
void expect_valid_bow_tie_mesh(const Mesh& input, const Mesh& bow_ties);

}  // namespace auxmesh::test
