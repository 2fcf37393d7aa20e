#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, bake the default beach, play it
# headless; writes out/beach.bwave, out/beach.png and out/bench.json, prints the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP threads that spin on a shared 2-core machine slow the solver up to 10x; wait passively.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
./scripts/build.sh
mkdir -p out
./build/bake/breakwave-bake bake data/scenes/beach.toml -o out/beach.bwave
./build/bake/breakwave-bake info out/beach.bwave
./build/engine/breakwave-bench out/beach.bwave --frames 300 --lines 256 --size 1280x720 \
  --png out/beach.png --json out/bench.json
echo "demo: wrote out/beach.bwave, out/beach.png, out/bench.json"
