#!/usr/bin/env bash
# Side-by-side measurement of `auxmesh remesh` against Blender's QuadriFlow.
#
#   scripts/compare_remeshers.sh [OUTDIR]          (run from the repository root; OUTDIR default /tmp/compare)
#
# Environment:
#   AUXMESH       the auxmesh binary               (default build/auxmesh)
#   AUXMESH_DATA  folder with manifest.tsv          (default ../shared/data)
#   BLENDER       the blender binary                (default blender)
#   QUADRIFLOW_PY Blender script                    (default ../shared/tools/blender_quadriflow.py)
#   QUADS         target quad count for both        (default 3000)
#   LATTICE_SIZE  lattice print size in mm           (default 100)
#   REMESH_ARGS   extra `auxmesh remesh` options, split on spaces (e.g. --lattice-flow; default none)
#
# For every manifest line of kind `triangle`: remesh with auxmesh (--quads 3000) and with QuadriFlow
# (target 3000 faces); measure each output with `auxmesh info --distance-to`, `auxmesh extract`,
# `auxmesh lattice --size 100`, `prusa-slicer --info` and `admesh`. One TSV row per mesh and remesher
# is printed and written to OUTDIR/table.tsv; every tool's full output is kept in OUTDIR/logs/.
#
# If blender is not installed, QuadriFlow is not run. The script then measures the QuadriFlow outputs
# already in the data folder (NAME_quadriflow.obj, made with the same Blender script, target 3000,
# seed 0, see SOURCES.md) as remesher `quadriflow_precomputed`, with seconds NA; meshes without such a
# file get no QuadriFlow row.
set -euo pipefail

OUT=${1:-/tmp/compare}
AUXMESH=${AUXMESH:-build/auxmesh}
DATA=${AUXMESH_DATA:-../shared/data}
BLENDER=${BLENDER:-blender}
QUADRIFLOW_PY=${QUADRIFLOW_PY:-../shared/tools/blender_quadriflow.py}
QUADS=${QUADS:-3000}
LATTICE_SIZE=${LATTICE_SIZE:-100}
REMESH_ARGS=${REMESH_ARGS:-}
LOG="$OUT/logs"
mkdir -p "$OUT" "$LOG"

# The binary may be rebuilt while this runs: wait for it, then run a private copy so every row uses one build.
for _ in 1 2 3 4 5; do [[ -x "$AUXMESH" ]] && break; echo "waiting for $AUXMESH ..." >&2; sleep 60; done
[[ -x "$AUXMESH" ]] || { echo "error: auxmesh binary $AUXMESH not found or not executable" >&2; exit 1; }
sleep 2  # a binary still being linked changes size; take the copy once it is stable
cp "$AUXMESH" "$OUT/auxmesh.bin"
{ echo "binary: $AUXMESH (copied to $OUT/auxmesh.bin)"; ls -l --time-style=full-iso "$AUXMESH"; md5sum "$OUT/auxmesh.bin"
  "$OUT/auxmesh.bin" --version 2>&1 || true; echo "git: $(git rev-parse HEAD 2>/dev/null || echo NA) $(git status --short 2>/dev/null | wc -l) changed files"
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"; } >"$OUT/binary.txt"
AUXMESH="$OUT/auxmesh.bin"
[[ -f "$DATA/manifest.tsv" ]] || { echo "error: $DATA/manifest.tsv not found" >&2; exit 1; }

have_blender=0
if command -v "$BLENDER" >/dev/null 2>&1; then have_blender=1; else
  echo "note: blender ($BLENDER) is not installed: QuadriFlow is not run;" \
       "measuring the precomputed $DATA/NAME_quadriflow.obj files instead where they exist" >&2
fi
have_slicer=0; command -v prusa-slicer >/dev/null 2>&1 && have_slicer=1
have_admesh=0; command -v admesh >/dev/null 2>&1 && have_admesh=1

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

# run LOGFILE CMD...: runs CMD with stdout+stderr to LOGFILE; sets RC and SECS (wall time), never fails.
run() {
  local logf=$1; shift
  local t0 t1
  t0=$(now)
  RC=0
  "$@" </dev/null >"$logf" 2>&1 || RC=$?
  t1=$(now)
  SECS=$(elapsed "$t0" "$t1")
  echo "\$ $* (exit $RC, ${SECS} s)" >>"$LOG/commands.txt"
}

# field LOGFILE SED_EXPR: first match of a sed -n 's/.../\1/p' expression, or NA.
field() {
  local v
  v=$(sed -n "$2" "$1" 2>/dev/null | head -n 1) || v=""
  [[ -n "$v" ]] && echo "$v" || echo NA
}

# jnum FILE JQ_FILTER: a JSON value, or NA.
jnum() {
  local v
  [[ -s "$1" ]] || { echo NA; return; }
  v=$(jq -r "$2 // empty" "$1" 2>/dev/null | head -n 1) || v=""
  [[ -n "$v" ]] && echo "$v" || echo NA
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "NA" || b == "NA" || b + 0 == 0) print "NA"; else printf "%.3f", a / b }'; }

HEADER="mesh	remesher	quads	seconds	regular_fraction	irregular	hausdorff	mean_distance	hausdorff_over_mean_edge	topology_kept	paired	internally_paired	lattice_ok	lattice_seconds	filled_faces	slicer_ok	admesh_ok	remesh_internal_seconds	bowtie_mesh_faces	bow_ties	notes"
echo "$HEADER" >"$OUT/table.tsv"
echo "$HEADER"

# measure NAME REMESHER IN QUADMESH SECONDS INTERNAL_SECONDS NOTES IN_CHI IN_COMP IN_LOOPS
measure() {
  local name=$1 rem=$2 in=$3 q=$4 secs=$5 isecs=$6 notes=$7 ichi=$8 icomp=$9 iloops=${10}
  local tag="${name}_${rem}"
  local quads=NA reg=NA irr=NA haus=NA mean=NA hoe=NA topo=NA paired=NA ipaired=NA
  local lat_ok=NA lat_secs=NA filled=NA slicer_ok=NA admesh_ok=NA bowties=NA btfaces=NA

  if [[ ! -s "$q" ]]; then
    notes="${notes:+$notes; }no output mesh"
  else
    # 3. topology, regularity and distance to the input
    run "$LOG/${tag}_info.txt" "$AUXMESH" info "$q" --distance-to "$in"
    local inf="$LOG/${tag}_info.txt"
    if [[ $RC -ne 0 ]]; then
      notes="${notes:+$notes; }info refused (exit $RC): $(grep -m1 -iE 'error|refus|not|cannot' "$inf" || tail -n 1 "$inf")"
      quads=$(field "$inf" 's/^faces: \([0-9]*\).*/\1/p')
    else
      quads=$(field "$inf" 's/^faces: \([0-9]*\).*/\1/p')
      irr=$(field "$inf" 's/^irregular vertices: \([0-9]*\) .*/\1/p')
      reg=$(field "$inf" 's/^irregular vertices: .*regular fraction \([0-9.eE+-]*\)).*/\1/p')
      haus=$(field "$inf" 's/^distance to .*: Hausdorff \([0-9.eE+-]*\),.*/\1/p')
      mean=$(field "$inf" 's/^distance to .*: Hausdorff .*, mean \([0-9.eE+-]*\).*/\1/p')
      local edge chi comp loops sizes
      edge=$(field "$inf" 's/^edge length: mean \([0-9.eE+-]*\),.*/\1/p')
      hoe=$(ratio "$haus" "$edge")
      chi=$(field "$inf" 's/^Euler characteristic: \(-\{0,1\}[0-9]*\).*/\1/p')
      comp=$(field "$inf" 's/^components: \([0-9]*\).*/\1/p')
      loops=$(field "$inf" 's/^boundary loops: \([0-9]*\).*/\1/p')
      if [[ "$chi" == "$ichi" && "$comp" == "$icomp" && "$loops" == "$iloops" ]]; then topo=yes
      else topo="no(chi $chi/$ichi comp $comp/$icomp loops $loops/$iloops)"; fi
      sizes=$(field "$inf" 's/^faces by size: \(.*\)/\1/p')
      [[ "$sizes" == *quads && "$sizes" != *,* ]] || notes="${notes:+$notes; }not pure quads: $sizes"
    fi

    # 4. bow tie extraction
    run "$LOG/${tag}_extract.txt" "$AUXMESH" extract "$q" -o "$OUT/${tag}_bowties.ply"
    if [[ $RC -ne 0 ]]; then
      notes="${notes:+$notes; }extract failed (exit $RC): $(tail -n 1 "$LOG/${tag}_extract.txt")"
    else
      paired=$(field "$LOG/${tag}_extract.txt" 's/^ *paired quads  *\([0-9]*\).*/\1/p')
      ipaired=$(field "$LOG/${tag}_extract.txt" 's/^ *internally paired quads  *\([0-9]*\).*/\1/p')
      btfaces=$(head -c 4096 "$OUT/${tag}_bowties.ply" | tr -d '\r' | sed -n 's/^element face \([0-9]*\)$/\1/p' | head -n 1 || true)
      [[ -n "$btfaces" ]] || btfaces=NA
    fi

    # 5. printable lattice and two independent STL checkers
    local stl="$OUT/${tag}_lattice.stl" lj="$OUT/${tag}_lattice.json"
    rm -f "$stl" "$lj"
    run "$LOG/${tag}_lattice.txt" timeout 600 "$AUXMESH" lattice "$q" --size "$LATTICE_SIZE" -o "$stl" --report "$lj"
    lat_secs=$SECS
    local lrc=$RC
    if [[ $lrc -eq 124 ]]; then notes="${notes:+$notes; }lattice timed out (600 s)"; fi
    if [[ -s "$lj" ]]; then
      filled=$(jq -r '[.repairs[]? | select(.action | startswith("fill")) | .count] | add // 0' "$lj" 2>/dev/null || echo NA)
      bowties=$(jnum "$lj" '.bow_ties')
      local checks
      checks=$(jq -r '[.closed, .manifold, (.self_intersecting | not), .outward_oriented] | all' "$lj" 2>/dev/null || echo false)
      if [[ $lrc -eq 0 && "$checks" == true ]]; then lat_ok=yes; else lat_ok="no(exit $lrc, checks $checks)"; fi
      local pieces cavities
      pieces=$(jnum "$lj" '.pieces'); cavities=$(jnum "$lj" '.cavities')
      [[ "$pieces" == NA || "$pieces" == "$icomp" ]] || notes="${notes:+$notes; }lattice has $pieces pieces (input $icomp components)"
      [[ "$cavities" == NA || "$cavities" == 0 ]] || notes="${notes:+$notes; }lattice has $cavities closed cavities (admesh/slicer count them as parts)"
      local detail
      detail=$(jq -r '[.repairs[]? | "\(.action)=\(.count)"] | join(",")' "$lj" 2>/dev/null || true)
      [[ -n "$detail" ]] && echo "$tag	$detail" >>"$OUT/lattice_repairs.tsv"
    else
      lat_ok="no(exit $lrc, no report)"
      notes="${notes:+$notes; }lattice: $(tail -n 1 "$LOG/${tag}_lattice.txt")"
    fi

    if [[ -s "$stl" ]]; then
      if [[ $have_slicer -eq 1 ]]; then
        run "$LOG/${tag}_prusa.txt" timeout 600 prusa-slicer --info "$stl"
        local pf="$LOG/${tag}_prusa.txt"
        if [[ $RC -eq 0 ]] && grep -q '^manifold = yes' "$pf" && ! grep -qiE 'error|open_edges|repaired|warning' "$pf"; then
          slicer_ok=yes
        else
          slicer_ok="no(exit $RC: $(grep -m1 -iE '^manifold|error|open_edges' "$pf" | tr -d '\t' || true))"
        fi
      else slicer_ok=not_installed; fi
      if [[ $have_admesh -eq 1 ]]; then
        run "$LOG/${tag}_admesh.txt" timeout 600 admesh "$stl"
        local af="$LOG/${tag}_admesh.txt" bad="" k v
        for k in "Degenerate facets" "Edges fixed" "Facets removed" "Facets added" "Facets reversed" "Backwards edges"; do
          v=$(field "$af" "s/^$k *: *\([0-9]*\).*/\1/p")
          [[ "$v" == 0 ]] || bad="${bad:+$bad,}$k=$v"
        done
        # admesh counts shells: the material pieces plus any closed cavities inside them, which the
        # lattice report counts as "components" (pieces + cavities); the piece count must equal the input's.
        local parts shells
        parts=$(field "$af" 's/^Number of parts *: *\([0-9]*\).*/\1/p')
        shells=$(jnum "$lj" '.components')
        [[ "$shells" != NA ]] || shells=$icomp
        [[ "$parts" == "$shells" ]] || bad="${bad:+$bad,}parts=$parts(lattice shells $shells)"
        if [[ $RC -eq 0 && -z "$bad" ]]; then admesh_ok=yes; else admesh_ok="no(exit $RC${bad:+ $bad})"; fi
      else admesh_ok=not_installed; fi
    fi
  fi

  local row="$name	$rem	$quads	$secs	$reg	$irr	$haus	$mean	$hoe	$topo	$paired	$ipaired	$lat_ok	$lat_secs	$filled	$slicer_ok	$admesh_ok	$isecs	$btfaces	$bowties	${notes:--}"
  echo "$row" >>"$OUT/table.tsv"
  echo "$row"
}

: >"$LOG/commands.txt"
: >"$OUT/lattice_repairs.tsv"
: >"$OUT/inputs.tsv"
while IFS=$'\t' read -r file kind _rest; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  [[ "$kind" == triangle ]] || continue
  name=${file%.*}
  in="$DATA/$file"

  # the input's topology
  run "$LOG/${name}_input_info.txt" "$AUXMESH" info "$in" --allow-non-quads
  ichi=$(field "$LOG/${name}_input_info.txt" 's/^Euler characteristic: \(-\{0,1\}[0-9]*\).*/\1/p')
  icomp=$(field "$LOG/${name}_input_info.txt" 's/^components: \([0-9]*\).*/\1/p')
  iloops=$(field "$LOG/${name}_input_info.txt" 's/^boundary loops: \([0-9]*\).*/\1/p')
  echo "$name	input	chi=$ichi components=$icomp boundary_loops=$iloops	(manifest: $(cut -f2-4 <<<"$_rest" | tr '\t' ' '))" >>"$OUT/inputs.tsv"

  # 1. auxmesh remesh
  q="$OUT/${name}_auxmesh.obj"; rm -f "$q" "$OUT/${name}_auxmesh.json"
  run "$LOG/${name}_auxmesh_remesh.txt" "$AUXMESH" remesh "$in" -o "$q" --quads "$QUADS" ${REMESH_ARGS:-} --report "$OUT/${name}_auxmesh.json"
  notes=""; [[ $RC -eq 0 ]] || notes="remesh failed (exit $RC): $(tail -n 1 "$LOG/${name}_auxmesh_remesh.txt")"
  measure "$name" auxmesh "$in" "$q" "$SECS" "$(jnum "$OUT/${name}_auxmesh.json" '.seconds | . * 100 | round / 100')" "$notes" "$ichi" "$icomp" "$iloops"

  # 2. QuadriFlow
  if [[ $have_blender -eq 1 ]]; then
    q="$OUT/${name}_quadriflow.obj"; rm -f "$q"
    run "$LOG/${name}_quadriflow_remesh.txt" "$BLENDER" -b --python "$QUADRIFLOW_PY" -- "$in" "$q" "$QUADS"
    notes=""; [[ $RC -eq 0 ]] || notes="blender failed (exit $RC)"
    qfs=$(field "$LOG/${name}_quadriflow_remesh.txt" 's/^QUADRIFLOW_SECONDS \([0-9.eE+-]*\).*/\1/p')
    [[ "$qfs" == NA ]] || qfs=$(awk -v s="$qfs" 'BEGIN { printf "%.2f", s }')
    measure "$name" quadriflow "$in" "$q" "$SECS" "$qfs" "$notes" "$ichi" "$icomp" "$iloops"
  elif [[ -f "$DATA/${name}_quadriflow.obj" ]]; then
    measure "$name" quadriflow_precomputed "$in" "$DATA/${name}_quadriflow.obj" NA NA \
      "blender not installed: measured $DATA/${name}_quadriflow.obj" "$ichi" "$icomp" "$iloops"
  else
    echo "note: $name: blender not installed and no $DATA/${name}_quadriflow.obj: no QuadriFlow row" >&2
  fi
done <"$DATA/manifest.tsv"

echo "wrote $OUT/table.tsv (logs in $LOG)" >&2
