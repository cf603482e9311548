cmake_minimum_required(VERSION 3.25)
project(auxmesh VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(AUXMESH_WERROR "Treat warnings as errors" OFF)
option(AUXMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUXMESH_BENCH "Build the benchmark program" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_options(-Wall -Wextra)
if(AUXMESH_WERROR)
  add_compile_options(-Werror)
endif()
if(AUXMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# One static library per stage of the pipeline, linked along the arrows
#   mesh <- io,  mesh <- extract <- lattice,  extract <- sheet <- mechanics,  io <- estimate,  mesh <- remesh.
# A stage's headers are reachable only through an include folder of its own in the build tree,
# so that a file including a stage its library does not link to fails to compile.
# Links ROOT/FOLDER to the source FOLDER, so that ROOT as an include folder reaches "FOLDER/...".
function(auxmesh_include_link root folder)
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
endfunction()

function(auxmesh_stage name folder)  # auxmesh_stage(NAME FOLDER [STAGES IT USES...])
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp ${folder}/internal/*.cpp)
  add_library(auxmesh_${name} STATIC ${sources})
  add_library(auxmesh::${name} ALIAS auxmesh_${name})
  set(include_root ${CMAKE_CURRENT_BINARY_DIR}/include/${name})
  auxmesh_include_link(${include_root} ${folder})
  target_include_directories(auxmesh_${name} PUBLIC $<BUILD_INTERFACE:${include_root}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/auxmesh>)
  set_property(GLOBAL APPEND PROPERTY AUXMESH_STAGES "${name}:${folder}")  # for cmake/install.cmake
  foreach(stage IN LISTS ARGN)
    target_link_libraries(auxmesh_${name} PUBLIC auxmesh_${stage})
  endforeach()
  if(name STREQUAL "mesh")
    # Surface_mesh with the filtered kernel is in nearly every file: compile it once.
    target_link_libraries(auxmesh_mesh PUBLIC CGAL::CGAL)
    # Spelled as every file includes it (through the include folder), so #pragma once matches.
    target_precompile_headers(auxmesh_mesh PRIVATE [["core/mesh/mesh_types.h"]])
  else()
    target_precompile_headers(auxmesh_${name} REUSE_FROM auxmesh_mesh)
  endif()
endfunction()

auxmesh_stage(mesh core/mesh)
auxmesh_stage(io io mesh)
auxmesh_stage(extract core/extract mesh)
auxmesh_stage(lattice core/lattice extract)
auxmesh_stage(sheet core/sheet extract)
auxmesh_stage(estimate core/estimate io)
auxmesh_stage(remesh core/remesh mesh)
auxmesh_stage(mechanics core/mechanics sheet)
target_link_libraries(auxmesh_io PRIVATE PkgConfig::LIB3MF PkgConfig::PUGIXML $<LINK_ONLY:PkgConfig::CAIRO>)
# Only the picture renderer includes Cairo.
set_source_files_properties(io/render_picture.cpp PROPERTIES INCLUDE_DIRECTORIES "${CAIRO_INCLUDE_DIRS}")
# The pairing runs its restarts and starts on several threads (core/extract/internal/parallel_tasks.h).
target_link_libraries(auxmesh_extract PRIVATE Threads::Threads)
target_link_libraries(auxmesh_remesh PRIVATE Eigen3::Eigen)
target_link_libraries(auxmesh_mechanics PRIVATE Eigen3::Eigen)
# CGAL's 3MF code is compiled only where CGAL_LINKED_WITH_3MF is defined, and it defines
# non-inline functions: so only in the one file that writes 3MF, without the shared PCH.
set_source_files_properties(io/write_3mf.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON COMPILE_DEFINITIONS CGAL_LINKED_WITH_3MF)
# Every stage, for the command, the tests, the benchmark and the fuzz targets.
add_library(auxmesh_lib INTERFACE)
target_link_libraries(auxmesh_lib INTERFACE auxmesh_lattice auxmesh_sheet auxmesh_estimate auxmesh_remesh auxmesh_mechanics
  nlohmann_json::nlohmann_json)
# The command's and the tests' own headers ("tools/...", "tests/...").
auxmesh_include_link(${CMAKE_CURRENT_BINARY_DIR}/include/programs tools)
auxmesh_include_link(${CMAKE_CURRENT_BINARY_DIR}/include/programs tests)
target_include_directories(auxmesh_lib INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include/programs)

file(GLOB AUXMESH_TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
add_executable(auxmesh ${AUXMESH_TOOL_SOURCES})
target_link_libraries(auxmesh PRIVATE auxmesh_lib CLI11::CLI11)
target_precompile_headers(auxmesh REUSE_FROM auxmesh_mesh)

enable_testing()
include(cmake/install.cmake)  # install rules, the CMake package auxmesh, the version header
file(GLOB AUXMESH_TEST_SOURCES CONFIGURE_DEPENDS tests/support/*.cpp tests/unit/*/*.cpp tests/cli/*.cpp tests/property/*.cpp)
add_executable(auxmesh_tests ${AUXMESH_TEST_SOURCES})
target_link_libraries(auxmesh_tests PRIVATE auxmesh_lib GTest::gtest GTest::gtest_main)
target_precompile_headers(auxmesh_tests REUSE_FROM auxmesh_mesh)
target_compile_definitions(auxmesh_tests PRIVATE
  AUXMESH_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  AUXMESH_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
  AUXMESH_BINARY="$<TARGET_FILE:auxmesh>")
add_dependencies(auxmesh_tests auxmesh auxmesh_docs)  # the tests run the command and read its man page
include(GoogleTest)
gtest_discover_tests(auxmesh_tests DISCOVERY_TIMEOUT 60)

if(AUXMESH_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench)
    file(GLOB AUXMESH_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
    if(AUXMESH_BENCH_SOURCES)
      add_executable(auxmesh_bench ${AUXMESH_BENCH_SOURCES} tools/huge_pages.cpp)  # large arrays on huge pages, as the command
      target_link_libraries(auxmesh_bench PRIVATE auxmesh_lib benchmark::benchmark)
      target_precompile_headers(auxmesh_bench REUSE_FROM auxmesh_mesh)
      target_compile_definitions(auxmesh_bench PRIVATE
        AUXMESH_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
    endif()
  endif()
endif()
