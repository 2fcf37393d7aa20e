#!/usr/bin/env bash
# The hero views of the default beach at the moment its crest overturns most, as one
# contact sheet: docs/images/hero-views.png (overview, shore / crest, profile; 1280x720 each,
# tiled at half size). Bakes out/beach.bwave first if it is missing. Needs a built tree
# (./scripts/build.sh); rerun after any change to the renderer, the runtime or the bake.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f out/beach.bwave ]; then
  mkdir -p out
  OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} ./build/bake/breakwave-bake bake data/scenes/beach.toml -o out/beach.bwave
fi
mkdir -p out/hero docs/images
views="overview shore crest profile"
for view in $views; do
  ./build/engine/breakwave-bench out/beach.bwave --camera "$view" --time overturn --frames 1 --warmup 0 \
    --lines 256 --size 1280x720 --png "out/hero/$view.png" > /dev/null
done
./build/engine/breakwave-contact-sheet docs/images/hero-views.png --columns 2 \
  $(for view in $views; do echo "out/hero/$view.png"; done)
