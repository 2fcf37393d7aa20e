#!/usr/bin/env bash
# Reruns the speed/accuracy trade study (docs/trade-study.md) from a clean build:
#   1. bakes the beach and the wharf at each resolution with `breakwave-bake measure`
#      (bake time, peak memory, the wave's observables; one bake at a time, niced),
#   2. measures the runtime knobs on the default beach (lod_error: build time against surface
#      error in mm and in pixels; breakwave-bench: llvmpipe fps),
#   3. analyses them against the finest bake and against theory (scripts/trade/analyse.py),
#      which rewrites data/trade/curves.toml (read by `breakwave-bake plan`), data/trade/plots/
#      and the tables of docs/trade-study.md,
#   4. draws docs/images/trade-*.png with gnuplot (installed by install-deps.sh --plots).
# Usage: scripts/trade-report.sh [--stage all|bakes|runtime|analyse|plots] [--build DIR]
# It is not part of the test command; on the shared 2-core machine it takes about an hour.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=all build=build-trade
while [[ $# -gt 0 ]]; do
  case "$1" in
    --stage) stage=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    *) echo "trade-report: unknown argument $1" >&2; exit 2 ;;
  esac
done
run() { [[ $stage == all || $stage == "$1" ]]; }
export OMP_WAIT_POLICY=passive  # the machine is shared: a spinning wait steals the other core
data=data/trade out=out/trade
mkdir -p "$data/bakes" "$out"
start=$(date +%s)

if run bakes || run runtime; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target breakwave-bake breakwave-bench lod_error
fi

# Scene, preset, extra overrides; the name of each measurement file.
BAKES=(
  "beach draft" "beach default" "beach fine" "beach default physics.l0=0.014"
  "wharf draft" "wharf default" "wharf fine"
)
if run bakes; then
  for spec in "${BAKES[@]}"; do
    read -r scene preset set <<<"$spec"
    name=$scene-$preset${set:+-l0-${set#physics.l0=}}
    echo "== $(date -u +%H:%M:%S) bake $name, $(uptime)"
    nice -n 5 "$build/bake/breakwave-bake" measure "data/scenes/$scene.toml" --preset "$preset" \
      ${set:+--set "$set"} --json "$data/bakes/$name.json" -o "$out/$name.bwave"
  done
fi

if run runtime; then
  [[ -f $out/beach-default.bwave ]] || nice -n 5 "$build/bake/breakwave-bake" measure data/scenes/beach.toml \
    --json "$out/beach-default.json" -o "$out/beach-default.bwave"
  echo "== $(date -u +%H:%M:%S) runtime knobs, $(uptime)"
  nice -n 5 "$build/tests/runtime/lod_error" --asset "$out/beach-default.bwave" --frames 60 \
    --json "$data/runtime-knobs.json"
  echo "== $(date -u +%H:%M:%S) llvmpipe frame rate, $(uptime)"
  scripts/trade/bench-lines.sh "$build/engine/breakwave-bench" "$out/beach-default.bwave" "$data/runtime-fps.json"
fi

if run analyse; then
  python3 scripts/trade/analyse.py "$data" docs/trade-study.md
fi

if run plots; then
  ./scripts/install-deps.sh --plots
  gnuplot -e "data='$data/plots'; images='docs/images'" scripts/trade/plots.gp
fi
echo "== trade-report took $(( $(date +%s) - start )) s"
