#!/bin/bash
# Alternated whole beach bakes of two breakwave-bake binaries, per OpenMP wait setting:
#   scripts/bake-ab.sh OLD_BINARY NEW_BINARY [ROUNDS] [SCENE]
# Prints simulation ms/step, whole bake / simulation and CPU/wall seconds per run, with the
# load average before each run (docs/performance.md, "The whole bake").
set -euo pipefail
old=$1 new=$2 rounds=${3:-2} scene=${4:-data/scenes/beach.toml}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  for wait in default GOMP_SPINCOUNT=10000 OMP_WAIT_POLICY=passive; do
    for bin in "$old" "$new"; do
      setting=$([ "$wait" = default ] && echo "" || echo "$wait")
      load=$(cut -d' ' -f1 /proc/loadavg)
      log=$(env $setting /usr/bin/time -f "user %U s wall %e s" "$bin" bake "$scene" -o "$out/a.bwave" 2>&1)
      echo "round $r | $wait | $bin | load $load | $(echo "$log" | grep -oE 'simulation [0-9.]+ s \([0-9.]+ ms/step\)|whole bake / simulation = [0-9.]+|user [0-9.]+ s wall [0-9.]+ s' | tr '\n' ' ')"
    done
  done
done
