#!/usr/bin/env bash
# The two Quick start commands of the README:
#   bash scripts/dev.sh demo   installs what is missing, builds, and runs the main job on models/goblet.obj
#   bash scripts/dev.sh test   installs what is missing, checks the formatting, builds, and runs the
#                            whole test suite: the unit tests, then (scripts/ci_sanitize.sh) the same under ASan and UBSan
#                            with clang and each fuzz target for 30 s
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ ninja-build ccache pkg-config
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev lib3mf-dev libzip-dev libpugixml-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcairo2-dev help2man
  clang libclang-rt-14-dev clang-format-14
  admesh prusa-slicer unzip)

install_deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing: ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Paths relative to the checkout, so that ccache reuses objects across clones in other folders.
export CCACHE_BASEDIR="$PWD"

build() {  # build DIR [cmake options...]
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j "$(nproc)"
}

# Every C++ source as .clang-format lays it out (Google style at 120 columns).
check_format() {
  git ls-files '*.cpp' '*.h' | xargs clang-format-14 --dry-run --Werror
}

case "${1:-}" in
  demo)
    install_deps
    build build
    mkdir -p out
    ./build/auxmesh extract models/goblet.obj -o out/goblet_bowties.ply --report out/goblet_extract.json \
      --picture out/goblet_bowties.png
    ./build/auxmesh lattice models/goblet.obj -o out/goblet_lattice.stl --size 100 --report out/goblet_lattice.json
    ./build/auxmesh preview out/goblet_lattice.stl -o out/goblet_lattice.png
    ./build/auxmesh model goblet --size 100 -o out/goblet_100mm.obj
    ./build/auxmesh estimate out/goblet_lattice.stl --compare out/goblet_100mm.obj --report out/goblet_estimate.json
    # docs/printing.md: FDM as a lattice is printed (single-wall struts, thin-strut settings: half the
    # solid's time), then with supports and SLA at 40 mm (slices with supports are slow, and the 100 mm
    # lattice does not fit the default resin printer), each against the solid
    ./build/auxmesh lattice models/goblet.obj -o out/goblet_lattice_single_wall.stl --size 100 --single-wall
    ./build/auxmesh estimate out/goblet_lattice_single_wall.stl --compare out/goblet_100mm.obj --thin-struts --breakdown
    # the vase remeshed at 26 mm cells, the finest near 28 mm whose lattice closes no colliding faces
    ./build/auxmesh lattice models/vase.obj -o out/vase_lattice_single_wall.stl --size 100 --cell 26 --single-wall
    ./build/auxmesh model vase --size 100 -o out/vase_100mm.obj
    ./build/auxmesh estimate out/vase_lattice_single_wall.stl --compare out/vase_100mm.obj --thin-struts
    ./build/auxmesh lattice models/goblet.obj -o out/goblet_lattice_40.stl --size 40 --printer sla
    ./build/auxmesh model goblet --size 40 -o out/goblet_40mm.obj
    ./build/auxmesh estimate out/goblet_lattice_40.stl --compare out/goblet_40mm.obj --supports
    ./build/auxmesh estimate out/goblet_lattice_40.stl --compare out/goblet_40mm.obj --printer sla --supports \
      --resin-layer-height 0.1 --report out/goblet_sla.json
    echo "wrote out/goblet_bowties.ply, out/goblet_lattice.stl (pictured in out/goblet_lattice.png) and their JSON reports"
    ;;
  test)
    install_deps
    check_format
    build build -DAUXMESH_WERROR=ON
    (cd build && ctest --output-on-failure -j "$(nproc)")
    bash scripts/ci_sanitize.sh
    ;;
  *)
    echo "usage: bash scripts/dev.sh demo|test" >&2
    exit 2
    ;;
esac
