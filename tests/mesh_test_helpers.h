// Test helpers for reading, checking and writing meshes: a scratch folder for files a test
// writes, checks of refusals and their messages, small soups built in code, the shared data.
#pragma once

#include "core/errors.h"
#include "core/polygon_soup.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace auxmesh::mesh_testing {

// An empty folder of its own for the running test, removed with everything in it at the end.
class ScratchFolder {
 public:
  ScratchFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("auxmesh-" + std::string(test->test_suite_name()) + "-" + test->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  // Writes contents byte for byte and returns the file's path.
  std::filesystem::path write(const std::string& name, std::string_view contents) const {
    const auto file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

inline std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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

inline PolygonSoup make_soup(std::vector<std::array<double, 3>> points, std::vector<std::vector<std::size_t>> faces) {
  return PolygonSoup{std::move(points), std::move(faces)};
}

// Unit cube [0,1]^3 as 6 quads oriented outwards.
inline PolygonSoup cube_soup() {
  return make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                   {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
}

// Open W x H grid of unit quads in z = 0, normal +z; vertex (i, j) is j * (W + 1) + i.
inline PolygonSoup grid_soup(std::size_t width, std::size_t height) {
  PolygonSoup soup;
  for (std::size_t j = 0; j <= height; ++j)
    for (std::size_t i = 0; i <= width; ++i) soup.points.push_back({double(i), double(j), 0.0});
  const auto at = [&](std::size_t i, std::size_t j) { return j * (width + 1) + i; };
  for (std::size_t j = 0; j < height; ++j)
    for (std::size_t i = 0; i < width; ++i) soup.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return soup;
}

// Closed torus of W x H quads (W, H >= 3), outward orientation.
inline PolygonSoup torus_soup(std::size_t around, std::size_t tube) {
  PolygonSoup soup;
  constexpr double pi = 3.14159265358979323846;
  for (std::size_t j = 0; j < tube; ++j)
    for (std::size_t i = 0; i < around; ++i) {
      const double u = 2 * pi * double(i) / double(around), v = 2 * pi * double(j) / double(tube);
      const double r = 2 + 0.75 * std::cos(v);
      soup.points.push_back({r * std::cos(u), r * std::sin(u), 0.75 * std::sin(v)});
    }
  const auto at = [&](std::size_t i, std::size_t j) { return (j % tube) * around + i % around; };
  for (std::size_t j = 0; j < tube; ++j)
    for (std::size_t i = 0; i < around; ++i) soup.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return soup;
}

// Path of a file in the shared test data, or empty when that folder is absent.
inline std::filesystem::path shared_data(const std::string& name) {
  const std::filesystem::path folder = AUXMESH_SHARED_DATA;
  return std::filesystem::is_directory(folder) ? folder / name : std::filesystem::path();
}

#define AUXMESH_SHARED_FILE_OR_SKIP(variable, name)                                         \
  const std::filesystem::path variable = ::auxmesh::mesh_testing::shared_data(name);       \
  if (variable.empty()) GTEST_SKIP() << "no shared test data folder " << AUXMESH_SHARED_DATA

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line and captures its output.
inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Whether a program (prusa-slicer, admesh, unzip) is on the PATH.
inline bool tool_installed(const std::string& program) {
  return run_command("command -v " + program + " >/dev/null").exit_code == 0;
}

}  // namespace auxmesh::mesh_testing
