#include "tests/support/bad_input_corpus.h"

#include "io/internal/write_formats.h"
#include "tests/support/files.h"
#include "tests/support/meshes.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

namespace auxmesh::test {
namespace {

using SoupWriter = void (*)(std::ostream&, const PolygonSoup&);

std::string text_of(SoupWriter writer, const PolygonSoup& soup) {
  std::ostringstream out;
  writer(out, soup);
  return out.str();
}

std::string obj_of(const PolygonSoup& soup) { return text_of(internal::write_obj, soup); }
std::string off_of(const PolygonSoup& soup) { return text_of(internal::write_off, soup); }
std::string ply_of(const PolygonSoup& soup) {
  std::ostringstream out;
  internal::write_ply(out, soup, {});
  return out.str();
}
std::string stl_of(const PolygonSoup& soup) { return text_of(internal::write_stl_binary, soup); }
std::string ascii_stl_of(const PolygonSoup& soup) { return text_of(internal::write_stl_ascii, soup); }

// Line `number` (1-based) of text replaced by `line`.
std::string with_line(const std::string& text, std::size_t number, const std::string& line) {
  std::size_t begin = 0;
  for (std::size_t n = 1; n < number; ++n) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + line + text.substr(end);
}

std::string with_crlf(const std::string& text) {
  std::string crlf;
  for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  return crlf;
}

const std::string bom = "\xEF\xBB\xBF";

void put_u32(std::string& bytes, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes += static_cast<char>((value >> (8 * i)) & 0xff);
}
void put_float(std::string& bytes, float value) { put_u32(bytes, std::bit_cast<std::uint32_t>(value)); }

// Little-endian binary PLY with float coordinates and uint32 corner lists; list_length, when
// set, replaces the corner count of the last face (a lying length).
std::string binary_ply_of(const PolygonSoup& soup, std::optional<std::uint32_t> list_length = {}) {
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(soup.points.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                      std::to_string(soup.faces.size()) + "\nproperty list uint uint vertex_indices\nend_header\n";
  for (const auto& point : soup.points)
    for (const double c : point) put_float(bytes, static_cast<float>(c));
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const bool last = f + 1 == soup.faces.size();
    put_u32(bytes, last && list_length ? *list_length : static_cast<std::uint32_t>(soup.faces[f].size()));
    for (const std::size_t v : soup.faces[f]) put_u32(bytes, static_cast<std::uint32_t>(v));
  }
  return bytes;
}

// Bytes that look like a program file: an ELF header, then noise.
std::string garbage(std::size_t size) {
  std::string bytes = std::string(
      "\x7f"
      "ELF\x02\x01\x01\0",
      8);
  std::mt19937 random(7);
  while (bytes.size() < size) bytes += static_cast<char>(random() & 0xff);
  return bytes;
}

// Closed tetrahedron, outward: a valid triangle mesh.
PolygonSoup tetrahedron_soup() {
  return make_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
}

PolygonSoup cube_with(const std::function<void(PolygonSoup&)>& change) {
  PolygonSoup soup = cube_soup();
  change(soup);
  return soup;
}

void add_file_cases(std::vector<BadInput>& cases) {
  cases.push_back({"empty.obj", "", {"empty file"}, {}});
  cases.push_back({"empty.stl", "", {"empty file"}, {}});
  cases.push_back({"comments_only.obj", "# nothing\n\n# here\n", {"no vertices and no faces"}, {}});
  cases.push_back({"garbage.obj", garbage(4096), {"line 1", "binary data in a text file"}, {}});
  cases.push_back({"garbage.off", garbage(4096), {"line 1", "binary data in a text file"}, {}});
  cases.push_back({"garbage.ply", garbage(4096), {"not a PLY file"}, {}});
  cases.push_back({"garbage.stl", garbage(4096), {"binary STL header declares", "the file has 4096 bytes"}, {}});
  cases.push_back({"cube.3mf", garbage(64), {"cannot read '.3mf' files"}, {}});
  cases.push_back({"cube.xyz", obj_of(cube_soup()), {"cannot read '.xyz' files"}, {}});
}

void add_truncation_cases(std::vector<BadInput>& cases) {
  const std::string obj = obj_of(cube_soup());  // line 1 a comment, 2-9 vertices, 10-15 faces
  cases.push_back({"truncated_in_vertex.obj",
                   obj.substr(0, obj.find("v 1 1 0") + 5),
                   {"line 4", "unexpected end of file: expected the z coordinate of a vertex"},
                   {}});
  cases.push_back({"truncated_in_face.obj",
                   obj.substr(0, obj.rfind(' ', obj.rfind(' ') - 1)),
                   {"line 15", "face has 2 corners (at least 3 needed)"},
                   {}});
  const std::string off = off_of(cube_soup());  // line 2 the counts, 3-10 vertices, 11-16 faces
  cases.push_back({"truncated_in_vertices.off",
                   off.substr(0, off.find("0 1 1")),
                   {"line 9", "unexpected end of file", "vertex 7 (the header declares 8 vertices)"},
                   {}});
  cases.push_back({"truncated_in_faces.off",
                   off.substr(0, off.rfind(' ')),
                   {"line 16", "unexpected end of file", "a vertex index of face 5 (the header declares 6 faces)"},
                   {}});
  const std::string ply = ply_of(cube_soup());
  cases.push_back(
      {"truncated_ascii.ply", ply.substr(0, ply.size() - 4), {"face 5 (line", "the file ends inside this face"}, {}});
  cases.push_back({"truncated_header.ply", ply.substr(0, ply.find("end_header")), {"no end_header line"}, {}});
  const std::string binary_ply = binary_ply_of(cube_soup());
  cases.push_back({"truncated_binary.ply",
                   binary_ply.substr(0, binary_ply.size() - 6),
                   {"face 5: the file ends inside this face"},
                   {}});
  const PolygonSoup tetrahedron = tetrahedron_soup();
  const std::string stl = stl_of(tetrahedron);  // 84 + 4 * 50 bytes
  cases.push_back({"truncated_binary.stl",
                   stl.substr(0, 254),
                   {"binary STL header declares 4 triangles, which take 284 bytes, but the file has 254 bytes"},
                   {}});
  const std::string ascii_stl = ascii_stl_of(tetrahedron);
  cases.push_back({"truncated_ascii.stl",
                   ascii_stl.substr(0, ascii_stl.rfind("endloop")),
                   {"unexpected end of file: expected 'vertex' or 'endloop'"},
                   {}});
}

void add_lying_count_cases(std::vector<BadInput>& cases) {
  std::string stl = stl_of(tetrahedron_soup());
  stl.replace(80, 4, "\xff\xff\xff\xff");
  cases.push_back({"billions_of_triangles.stl", stl, {"binary STL header declares 4294967295 triangles"}, {}});
  cases.push_back({"billions_of_vertices.off",
                   "OFF\n3000000000 3000000000 0\n0 0 0\n1 0 0\n",
                   {"line 4", "unexpected end of file", "vertex 2 (the header declares 3000000000 vertices)"},
                   {}});
  std::string ply = binary_ply_of(cube_soup());
  ply.replace(ply.find("vertex 8"), 8, "vertex 3000000000");
  cases.push_back({"billions_of_vertices.ply", ply, {"the header declares 3000000000 vertex elements"}, {}});
  cases.push_back({"billions_of_corners.ply",
                   binary_ply_of(cube_soup(), 4'000'000'000u),
                   {"face 5: the file ends inside this face (a list of 4000000000 values)"},
                   {}});
  cases.push_back({"billions_of_corners.off",
                   with_line(off_of(cube_soup()), 16, "2000000000 3 0 4 7"),
                   {"line 16", "face 5 declares 2000000000 corners but the file ends before them"},
                   {}});
}

void add_coordinate_cases(std::vector<BadInput>& cases) {
  const std::string obj = obj_of(cube_soup());
  cases.push_back({"nan.obj", with_line(obj, 3, "v nan 0 0"), {"vertex 1 has a non-finite coordinate (nan)"}, {}});
  cases.push_back({"infinite.off",
                   with_line(off_of(cube_soup()), 5, "1 1 -inf"),
                   {"vertex 2 has a non-finite coordinate (-inf)"},
                   {}});
  cases.push_back(
      {"overflowing.obj", with_line(obj, 9, "v 0 1e999 1"), {"vertex 7 has a non-finite coordinate (inf)"}, {}});
  cases.push_back(
      {"near_1e30.obj", with_line(obj, 5, "v 0 1 1e30"), {"vertex 3 has coordinate 1e+30, beyond +-1e15"}, {}});
  PolygonSoup nan_tetrahedron = tetrahedron_soup();
  nan_tetrahedron.points[3][2] = std::numeric_limits<double>::quiet_NaN();
  cases.push_back({"nan.stl", stl_of(nan_tetrahedron), {"non-finite coordinate (nan)"}, {}});
  PolygonSoup huge_cube = cube_soup();
  huge_cube.points[6] = {1e30, 1e30, 1e30};
  cases.push_back({"near_1e30.ply", binary_ply_of(huge_cube), {"vertex 6 has coordinate 1e+30, beyond +-1e15"}, {}});
}

void add_index_cases(std::vector<BadInput>& cases) {
  const std::string obj = obj_of(cube_soup());
  cases.push_back({"index_out_of_range.obj",
                   with_line(obj, 12, "f 1 2 6 9"),
                   {"line 12", "vertex index 9 out of range (the file has 8 vertices)"},
                   {}});
  cases.push_back({"index_zero.obj",
                   with_line(obj, 10, "f 0 4 3 2"),
                   {"line 10", "vertex index 0 in a face (OBJ indices start at 1)"},
                   {}});
  cases.push_back({"index_before_start.obj",
                   with_line(obj, 10, "f -8 -5 -6 -9"),
                   {"line 10", "relative vertex index -9 reaches before the first vertex (8 vertices so far)"},
                   {}});
  cases.push_back({"index_beyond_64_bits.obj",
                   with_line(obj, 10, "f 1 99999999999999999999 3 2"),
                   {"line 10", "face corner '99999999999999999999' does not start with a vertex index"},
                   {}});
  const std::string off = off_of(cube_soup());
  cases.push_back({"index_out_of_range.off",
                   with_line(off, 11, "4 0 3 2 8"),
                   {"line 11", "face 0: vertex index 8 out of range (8 vertices)"},
                   {}});
  cases.push_back({"index_negative.off",
                   with_line(off, 11, "4 0 3 -2 1"),
                   {"line 11", "face 0: vertex index -2 out of range"},
                   {}});
  cases.push_back({"index_out_of_range.ply",
                   with_line(ply_of(cube_soup()), 19, "4 0 3 2 8"),
                   {"face 0 (line 19)", "vertex index 8 out of range (8 vertices)"},
                   {}});
}

void add_mesh_cases(std::vector<BadInput>& cases) {
  cases.push_back({"repeated_vertex.obj",
                   obj_of(cube_with([](PolygonSoup& s) {
                     s.faces[1] = {4, 5, 5, 7};
                   })),
                   {"face 1 (4, 5, 5, 7) repeats vertex 5 (a degenerate face)"},
                   {}});
  const PolygonSoup collinear =
      make_soup({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0}, {3, 1, 0}}, {{0, 1, 2, 3}, {0, 3, 5, 4}});
  cases.push_back(
      {"zero_area_quad.obj", obj_of(collinear), {"face 0 (0, 1, 2, 3) has area 0", "(a degenerate face)"}, {}});
  cases.push_back({"duplicate_face.off",
                   off_of(cube_with([](PolygonSoup& s) {
                     s.faces.push_back({7, 6, 5, 4});
                   })),
                   {"faces 1 and 6 have the same vertices (7, 6, 5, 4) (a duplicate face)"},
                   {}});
  cases.push_back({"non_manifold_edge.obj",
                   obj_of(cube_with([](PolygonSoup& s) {
                     s.points.push_back({0.5, -1, 0.5});
                     s.points.push_back({0.5, -1, 1.5});
                     s.faces.push_back({1, 0, 8, 9});
                   })),
                   {"edge (0, 1) is shared by 3 faces (0, 2, 6): a non-manifold edge"},
                   {}});
  cases.push_back({"non_manifold_vertex.ply",
                   ply_of(cube_with([](PolygonSoup& s) {
                     s.points.push_back({2, 2, 1});
                     s.points.push_back({2, 1, 1});
                     s.points.push_back({1, 2, 1});
                     s.faces.push_back({6, 9, 8, 10});
                   })),
                   {"vertex 6 is a non-manifold vertex: the faces around it form 2 separate fans"},
                   {}});
  cases.push_back({"inconsistent_orientation.obj",
                   obj_of(cube_with([](PolygonSoup& s) { std::reverse(s.faces[3].begin(), s.faces[3].end()); })),
                   {"faces 0 and 3 disagree in orientation across edge (2, 1)"},
                   {}});
  // Triangle and mixed meshes are no longer bad input: extract remeshes them to quads first.
  cases.push_back({"isolated_vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", {"the mesh has no faces"}, {}});
  cases.push_back({"isolated_vertices_only.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", {"the mesh has no faces"}, {}});
}

// Quirks that are fine on a valid file must not hide the line of a real error.
void add_quirk_with_error_cases(std::vector<BadInput>& cases) {
  cases.push_back({"crlf_with_error.obj",
                   with_crlf(with_line(obj_of(cube_soup()), 6, "v 0 0 one")),
                   {"line 6", "expected the z coordinate of a vertex, found 'one'"},
                   {}});
  cases.push_back(
      {"bom_with_error.off", bom + with_line(off_of(cube_soup()), 4, "1 0 zero"), {"line 4", "found 'zero'"}, {}});
  cases.push_back({"long_garbage_line.obj",
                   garbage_line(1 << 20) + "\n" + obj_of(cube_soup()),
                   {"line 1", "unknown statement '!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?!?...' (not an OBJ file?)"},
                   {}});
}

void add_shared_cases(std::vector<BadInput>& cases) {
  const struct {
    const char* name;
    const char* message;
  } shared[] = {
      {"nonmanifold_edge.obj", "edge (3, 5) is shared by 3 faces (0, 1, 2): a non-manifold edge"},
      {"nonmanifold_vertex.obj", "is a non-manifold vertex: the faces around it form 2 separate fans"},
      {"nonoriented_edge.obj", "faces 0 and 1 disagree in orientation"},
      {"prout.obj", "faces 248 and 566 have the same vertices (397, 398, 399) (a duplicate face)"},
      {"teapot.stl", "vertex 115 is a non-manifold vertex"},
  };
  for (const auto& file : shared) {
    const std::filesystem::path path = shared_data(file.name);
    if (!path.empty() && std::filesystem::exists(path)) cases.push_back({file.name, "", {file.message}, path});
  }
}

}  // namespace

std::string garbage_line(std::size_t size) {
  std::string line;
  line.reserve(size);
  while (line.size() < size) line += "!?";
  return line;
}

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> cases;
  add_file_cases(cases);
  add_truncation_cases(cases);
  add_lying_count_cases(cases);
  add_coordinate_cases(cases);
  add_index_cases(cases);
  add_mesh_cases(cases);
  add_quirk_with_error_cases(cases);
  add_shared_cases(cases);
  return cases;
}

std::vector<QuirkyInput> quirky_inputs() {
  const std::string obj = obj_of(cube_soup()), off = off_of(cube_soup()), ply = ply_of(cube_soup());
  const std::string stl = ascii_stl_of(tetrahedron_soup());
  const std::string long_comment = "# " + std::string(1 << 20, '-') + "\n";
  const std::string triangles = " --allow-non-quads";
  std::string long_name_stl = stl;
  long_name_stl.insert(stl.find('\n'), std::string(1 << 20, 'n'));
  std::string long_comment_ply = ply;
  long_comment_ply.insert(ply.find("format"), "comment" + std::string(1 << 20, ' ') + "c\n");
  return {
      {"crlf.obj", with_crlf(obj), obj, ""},
      {"crlf.off", with_crlf(off), off, ""},
      {"crlf.ply", with_crlf(ply), ply, ""},
      {"crlf.stl", with_crlf(stl), stl, triangles},
      {"bom.obj", bom + obj, obj, ""},
      {"bom.off", bom + off, off, ""},
      {"bom_crlf.ply", bom + with_crlf(ply), ply, ""},
      {"bom.stl", bom + stl, stl, triangles},
      {"long_comment.obj", long_comment + obj, obj, ""},
      {"long_comment.off", "OFF\n" + long_comment + off.substr(4), off, ""},
      {"long_comment.ply", long_comment_ply, ply, ""},
      {"long_solid_name.stl", long_name_stl, stl, triangles},
  };
}

std::vector<CorpusFile> fuzz_corpus() {
  const std::filesystem::path corpus = std::filesystem::path(AUXMESH_MODELS_DIR).parent_path() / "tests/fuzz/corpus";
  std::vector<CorpusFile> files;
  if (!std::filesystem::is_directory(corpus)) return files;
  for (const auto& folder : std::filesystem::directory_iterator(corpus))
    for (const auto& entry : std::filesystem::directory_iterator(folder.path()))
      if (entry.is_regular_file()) files.push_back({folder.path().filename().string(), entry.path()});
  std::sort(files.begin(), files.end(), [](const CorpusFile& a, const CorpusFile& b) { return a.file < b.file; });
  return files;
}

std::vector<std::filesystem::path> good_meshes() {
  std::vector<std::filesystem::path> meshes;
  for (const auto& entry : std::filesystem::directory_iterator(AUXMESH_MODELS_DIR))
    if (entry.path().extension() == ".obj") meshes.push_back(entry.path());
  std::sort(meshes.begin(), meshes.end());
  for (const std::string& name : shared_meshes({"quad"})) {
    const std::filesystem::path path = shared_data(name);
    if (!path.empty() && std::filesystem::exists(path)) meshes.push_back(path);
  }
  return meshes;
}

}  // namespace auxmesh::test
