#!/usr/bin/env bash
# llvmpipe frame rate against lines on a baked asset, full quality and the default LOD,
# interleaved (two rounds) so machine load hits both alike:
#   scripts/trade/bench-lines.sh BREAKWAVE_BENCH ASSET OUT.json
# Writes one JSON object per run ({lines, config, round, load, bench: breakwave-bench's JSON}).
set -euo pipefail
bench=$1 asset=$2 out=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
first=1
echo "[" >"$out.tmp"
for round in 1 2; do
  for lines in 16 64 256 1024; do
    for config in full-quality default-lod; do
      flag=$([[ $config == full-quality ]] && echo --full-quality || echo "")
      load=$(cut -d' ' -f1 /proc/loadavg)
      nice -n 5 "$bench" "$asset" --frames 100 --warmup 10 --lines "$lines" --size 1280x720 $flag \
        --json "$tmp/b.json" >/dev/null
      [[ $first == 1 ]] || echo "," >>"$out.tmp"
      first=0
      printf '{"lines": %d, "config": "%s", "round": %d, "load": %s, "bench": ' "$lines" "$config" "$round" "$load" >>"$out.tmp"
      cat "$tmp/b.json" >>"$out.tmp"
      echo "}" >>"$out.tmp"
    done
  done
done
echo "]" >>"$out.tmp"
mv "$out.tmp" "$out"
