// `auxmesh remesh`: the singularity cancellation runs by default and says so (stderr and report);
// --no-cancel-singular-pairs leaves it out. The vase at a 26 mm cell (pairing route) has 3-5 pairs
// the pass cancels (8 rotations and a collapse when this was written).
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace auxmesh {
namespace {

using test::run_auxmesh;
using test::shell_quoted;

TEST(CliRemesh, cancels_singular_pairs_by_default_and_not_with_no_cancel_singular_pairs) {
  test::ScratchFolder folder;
  const auto remesh = [&](const std::string& name, const std::string& flags) {
    const auto report = folder.file(name + ".json");
    const auto run = run_auxmesh("remesh " + shell_quoted(test::model_file("vase.obj")) + " -o " +
                                 shell_quoted(folder.file(name + ".obj")) +
                                 " --method pairing --cell 26 --size 100 --report " + shell_quoted(report) + flags);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return std::make_pair(nlohmann::json::parse(test::file_bytes(report)), run.output);
  };
  const auto [with, with_output] = remesh("with", "");
  const auto [without, without_output] = remesh("without", " --no-cancel-singular-pairs");
  const auto operations = [](const nlohmann::json& r) {
    return r["cancelled_singular_pairs"]["rotations"].get<std::size_t>() +
           r["cancelled_singular_pairs"]["collapses"].get<std::size_t>();
  };
  EXPECT_GT(operations(with), 0u) << with.dump();
  EXPECT_EQ(operations(without), 0u) << without.dump();
  EXPECT_LT(with["irregular_vertices"].get<std::size_t>(), without["irregular_vertices"].get<std::size_t>());
  EXPECT_EQ(with["euler_characteristic"], without["euler_characteristic"]);
  EXPECT_EQ(with["boundary_loops"], without["boundary_loops"]);
  EXPECT_NE(with_output.find("singular pairs cancelled by"), std::string::npos) << with_output;
  EXPECT_EQ(without_output.find("singular pairs cancelled"), std::string::npos) << without_output;
}

// The report's distance to the input is the one `auxmesh info --distance-to` measures on the
// written mesh (the same samples, in the input's units without --size).
TEST(CliRemesh, reports_the_distance_info_measures) {
  test::ScratchFolder folder;
  const auto in = test::model_file("wingnut.obj"), out = folder.file("w.obj"), report = folder.file("w.json");
  const auto run = run_auxmesh("remesh " + shell_quoted(in) + " -o " + shell_quoted(out) + " --quads 800 --report " +
                               shell_quoted(report));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json r = nlohmann::json::parse(test::file_bytes(report));
  const auto info = run_auxmesh("info " + shell_quoted(out) + " --distance-to " + shell_quoted(in));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const std::string distances = info.output.substr(info.output.find("distance to"));
  const double hausdorff = test::number_after(distances, "Hausdorff"), mean = test::number_after(distances, "mean");
  EXPECT_NEAR(hausdorff, r["hausdorff_mm"].get<double>(), 2e-5 * hausdorff) << info.output;
  EXPECT_NEAR(mean, r["mean_distance_mm"].get<double>(), 2e-5 * mean) << info.output;
}

}  // namespace
}  // namespace auxmesh
