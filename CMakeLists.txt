cmake_minimum_required(VERSION 3.25)
project(auxmesh VERSION 0.1.0 LANGUAGES CXX)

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
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)

add_compile_options(-Wall -Wextra)
if(AUXMESH_WERROR)
  add_compile_options(-Werror)
endif()
if(AUXMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: io/ reads, checks and writes; core/ holds the algorithms.
file(GLOB AUXMESH_LIB_SOURCES CONFIGURE_DEPENDS core/*.cpp core/internal/*.cpp io/*.cpp)
add_library(auxmesh_lib STATIC ${AUXMESH_LIB_SOURCES})
target_include_directories(auxmesh_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auxmesh_lib PUBLIC CGAL::CGAL nlohmann_json::nlohmann_json
  PkgConfig::LIB3MF PkgConfig::PUGIXML)
# CGAL's 3MF code is compiled only where CGAL_LINKED_WITH_3MF is defined, and it defines
# non-inline functions: so only in the one file that writes 3MF, without the shared PCH.
set_source_files_properties(io/write_3mf.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON COMPILE_DEFINITIONS CGAL_LINKED_WITH_3MF)
# Surface_mesh with the filtered kernel is in nearly every file: compile it once.
target_precompile_headers(auxmesh_lib PRIVATE core/mesh_types.h)

file(GLOB AUXMESH_TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
add_executable(auxmesh ${AUXMESH_TOOL_SOURCES})
target_link_libraries(auxmesh PRIVATE auxmesh_lib CLI11::CLI11)
target_precompile_headers(auxmesh REUSE_FROM auxmesh_lib)

enable_testing()
file(GLOB AUXMESH_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(auxmesh_tests ${AUXMESH_TEST_SOURCES})
target_link_libraries(auxmesh_tests PRIVATE auxmesh_lib GTest::gtest GTest::gtest_main)
target_precompile_headers(auxmesh_tests REUSE_FROM auxmesh_lib)
target_compile_definitions(auxmesh_tests PRIVATE
  AUXMESH_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  AUXMESH_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
  AUXMESH_BINARY="$<TARGET_FILE:auxmesh>")
add_dependencies(auxmesh_tests auxmesh)
include(GoogleTest)
gtest_discover_tests(auxmesh_tests DISCOVERY_TIMEOUT 60)

if(AUXMESH_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench)
    file(GLOB AUXMESH_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
    if(AUXMESH_BENCH_SOURCES)
      add_executable(auxmesh_bench ${AUXMESH_BENCH_SOURCES})
      target_link_libraries(auxmesh_bench PRIVATE auxmesh_lib benchmark::benchmark)
      target_precompile_headers(auxmesh_bench REUSE_FROM auxmesh_lib)
      target_compile_definitions(auxmesh_bench PRIVATE
        AUXMESH_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
    endif()
  endif()
endif()
