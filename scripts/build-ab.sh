#!/bin/bash
# A/B of the runtime's CPU build: this tree against an older revision, in one script.
#
#   scripts/build-ab.sh [OLD_REV] [ROUNDS] [ASSET]
#
# OLD_REV (default b314e30, the last runtime before the stateless spray: it reads asset format
# 2.0, so both sides read the same ASSET) is checked out in a detached git worktree beside the
# repository ($AB_OLD_DIR, default ../breakwave-ab-OLD_REV) and its runtime built there
# (Release, through ccache when there is one). A revision that reads only format 1 (36ddf03)
# needs an asset baked by its own breakwave-bake: pass it as OLD_ASSET=FILE.
# Both sides run tests/runtime/bench_build.cpp of this tree, compiled the same way against each
# side's runtime library: 256 lines, full quality (the default settings), the same 480 frames
# after a warm-up, thread-CPU medians per frame. The sides alternate, ROUNDS (5) times each, on
# ASSET (out/beach.bwave), on ASSET with this tree's lines along a curved coast (bench_build's
# `coast`; the old side builds the straight flume, as issue 13's 10 % bar compares), and on the
# synthetic asset each revision makes in process. Prints every run, then per case each side's
# median build and spray [ms], the ratio new / old, and whether both built the same output.
# This tree's runtime is built in $BUILD (build: configure it first, as the README says).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old_rev=${1:-b314e30} rounds=${2:-5} asset=${3:-out/beach.bwave}
old_asset=${OLD_ASSET:-$asset}
build=${BUILD:-build}
old_dir=${AB_OLD_DIR:-$root/../breakwave-ab-$old_rev}
cxx=${CXX:-c++}
cd "$root"
[ -f "$asset" ] || { echo "build-ab.sh: $asset: no such asset (bake it: README)" >&2; exit 1; }
[ -f "$old_asset" ] || { echo "build-ab.sh: $old_asset: no such asset" >&2; exit 1; }

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -d "$old_dir" ]; then
  git worktree add --detach "$old_dir" "$old_rev" >/dev/null
fi
if [ ! -f "$old_dir/build/CMakeCache.txt" ]; then
  cmake -S "$old_dir" -B "$old_dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    >/dev/null
fi
cmake --build "$old_dir/build" -j2 --target breakwave_runtime breakwave_runtime_synthetic >/dev/null
cmake --build "$build" -j2 --target breakwave_runtime breakwave_runtime_synthetic >/dev/null

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for side in old new; do
  dir=$([ "$side" = old ] && echo "$old_dir" || echo "$root")
  lib=$([ "$side" = old ] && echo "$old_dir/build" || echo "$root/$build")
  "$cxx" -O2 -std=c++20 -I"$dir/runtime/include" -I"$dir/tests/runtime" \
    tests/runtime/bench_build.cpp "$lib/tests/runtime/libbreakwave_runtime_synthetic.a" \
    "$lib/runtime/libbreakwave_runtime.a" -lzstd -o "$out/bench_build_$side"
done

echo "old $old_rev ($(git -C "$old_dir" log -1 --format=%h)) vs new $(git log -1 --format=%h)$(git diff --quiet HEAD -- runtime || echo '+changes'), $rounds rounds"
for r in $(seq "$rounds"); do
  for what in asset coast synthetic; do
    for side in old new; do
      file=$([ "$what" = synthetic ] && echo synthetic || { [ "$side" = old ] && echo "$old_asset" || echo "$asset"; })
      place=$([ "$what" = coast ] && [ "$side" = new ] && echo coast || echo straight)
      load=$(cut -d' ' -f1 /proc/loadavg)
      line=$("$out/bench_build_$side" "$file" 480 256 "$place")
      echo "$line" >>"$out/$what.$side"
      echo "round $r | $what | $side | load $load | $line"
    done
  done
done

median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
field() { awk -v k="$1" '{for (i = 1; i < NF; ++i) if ($i == k) print $(i + 1)}' "$2"; }
for what in asset coast synthetic; do
  name=$(case $what in synthetic) echo synthetic ;; coast) echo "$asset on a curved coast (old: straight)" ;; *) echo "$asset" ;; esac)
  for key in build spray; do
    o=$(field "$key" "$out/$what.old" | median) n=$(field "$key" "$out/$what.new" | median)
    echo "$name: $key median old $o ms, new $n ms, new / old $(awk -v a="$n" -v b="$o" 'BEGIN {printf "%.3f", a / b}')"
  done
  [ "$what" = coast ] && continue  # the sides build different surfaces there
  same=$([ "$(field digest "$out/$what.old" | sort -u)" = "$(field digest "$out/$what.new" | sort -u)" ] && echo "the same" || echo "different")
  echo "$name: $same output (digest of every frame's vertices, indices and sprites)"
done
