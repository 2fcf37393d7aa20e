#!/usr/bin/env bash
# The engine's frame rate against an older revision's, alternated in one script:
#   scripts/engine-fps-ab.sh [OLD_REV] [ROUNDS] [FRAMES]
# (defaults 36ddf03, 3 rounds, 300 frames; 1280x720, 256 lines, the default camera).
# OLD_REV is exported into its own tree outside this one ($BREAKWAVE_AB_DIR, default
# /tmp/breakwave-fps-OLD_REV), built there (bench and bake only, with ccache if set up) and
# given its own bake of the beach (the asset format differs between revisions). This tree's
# bench (build/engine/breakwave-bench, built beforehand) plays out/beach.bwave (baked if
# missing). Each round runs both benches at the default settings and at --full-quality,
# which one goes first alternating by round. Prints every run (with the load average
# before it), then per setting the median fps and CPU ms per frame of each and the ratios
# new / old (fps) and old / new (CPU: above 1 is faster). NEW_ARGS adds arguments to this
# tree's bench only (e.g. NEW_ARGS=--no-world: what the world around the wave costs).
set -euo pipefail
cd "$(dirname "$0")/.."
old_rev=${1:-36ddf03} rounds=${2:-3} frames=${3:-300}
old_dir=${BREAKWAVE_AB_DIR:-${TMPDIR:-/tmp}/breakwave-fps-$old_rev}
new_bench=build/engine/breakwave-bench
[ -x "$new_bench" ] || { echo "build $new_bench first (cmake --build build --target breakwave-bench)" >&2; exit 2; }
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
if [ ! -x "$old_dir/build/engine/breakwave-bench" ]; then
  mkdir -p "$old_dir"
  git archive "$old_rev" | tar -x -C "$old_dir"
  cmake -S "$old_dir" -B "$old_dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > /dev/null
  cmake --build "$old_dir/build" -j"$(nproc)" --target breakwave-bench breakwave-bake > /dev/null
fi
bake() {  # bake BAKE_BINARY SCENE_ROOT OUTPUT
  [ -f "$3" ] && return
  mkdir -p "$(dirname "$3")"
  (cd "$2" && "$1" bake data/scenes/beach.toml -o "$3" > /dev/null)
}
bake "$old_dir/build/bake/breakwave-bake" "$old_dir" "$old_dir/out/beach.bwave"
bake "$PWD/build/bake/breakwave-bake" "$PWD" "$PWD/out/beach.bwave"

results=$(mktemp)
trap 'rm -f "$results"' EXIT
run() {  # run NAME MODE BENCH ASSET
  local load log fps cpu  # $5: extra arguments (unquoted: words)
  load=$(cut -d' ' -f1 /proc/loadavg)
  log=$("$3" "$4" --frames "$frames" --lines 256 --size 1280x720 $([ "$2" = full ] && echo --full-quality) ${5:-})
  fps=$(echo "$log" | sed -n 's/^  fps \([0-9.]*\).*/\1/p')
  cpu=$(echo "$log" | sed -n 's/^  cpu time \([0-9.]*\).*/\1/p')
  echo "$1 $2 $fps $cpu" >> "$results"
  printf '%-4s %-8s load %5s  fps %6s  cpu %7s ms/frame\n' "$1" "$2" "$load" "$fps" "$cpu"
}
for r in $(seq "$rounds"); do
  for mode in default full; do
    if [ $((r % 2)) = 1 ]; then
      run old "$mode" "$old_dir/build/engine/breakwave-bench" "$old_dir/out/beach.bwave"
      run new "$mode" "$new_bench" out/beach.bwave "${NEW_ARGS:-}"
    else
      run new "$mode" "$new_bench" out/beach.bwave "${NEW_ARGS:-}"
      run old "$mode" "$old_dir/build/engine/breakwave-bench" "$old_dir/out/beach.bwave"
    fi
  done
done
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "medians of $rounds rounds, $frames frames each (old = $old_rev, new = $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- engine shaders || echo '+changes') ${NEW_ARGS:-})"
for mode in default full; do
  of=$(awk -v m="$mode" '$1 == "old" && $2 == m { print $3 }' "$results" | median)
  nf=$(awk -v m="$mode" '$1 == "new" && $2 == m { print $3 }' "$results" | median)
  oc=$(awk -v m="$mode" '$1 == "old" && $2 == m { print $4 }' "$results" | median)
  nc=$(awk -v m="$mode" '$1 == "new" && $2 == m { print $4 }' "$results" | median)
  awk -v m="$mode" -v of="$of" -v nf="$nf" -v oc="$oc" -v nc="$nc" 'BEGIN {
    printf "%-8s fps old %5.1f new %5.1f ratio %.3f | cpu ms/frame old %6.2f new %6.2f ratio %.3f\n",
      m, of, nf, nf / of, oc, nc, oc / nc }'
done
