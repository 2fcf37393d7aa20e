#!/bin/bash
# Alternated per-pass render times of two breakwave-bench binaries on the beach's hero views:
#   scripts/pass-times-ab.sh OLD_BENCH NEW_BENCH [ROUNDS] [ASSET] [EXTRA BENCH OPTIONS...]
# Each run: 1280x720, 256 lines, 20 frames after 5 of warm-up, --pass-times, at the moment of
# overturning. Prints, per view and binary, the median over the rounds of each run's median
# wall time of the ground, water, spray and ocean passes and the whole frame [ms], the CPU time per
# frame of all threads (llvmpipe's included; less swayed by other load) [ms], with the load
# average seen (the machine is shared: compare the two columns of one call, not calls).
set -euo pipefail
old=$1 new=$2 rounds=${3:-3} asset=${4:-out/beach.bwave}
shift $(($# < 4 ? $# : 4))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  for view in overview shore crest; do
    for side in old new; do
      bin=$([ "$side" = old ] && echo "$old" || echo "$new")
      "$bin" "$asset" --camera "$view" --time overturn --frames 20 --warmup 5 --lines 256 \
        --size 1280x720 --pass-times "$@" --json "$out/$view.$side.$r.json" > /dev/null
      cut -d' ' -f1 /proc/loadavg >> "$out/load"
    done
  done
done
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
keys = ["pass_ground", "pass_water", "pass_spray", "pass_ocean", "frame", "cpu"]
print("view       binary  " + "  ".join(f"{k:>11}" for k in keys))
for view in ["overview", "shore", "crest"]:
    for side in ["old", "new"]:
        runs = [json.load(open(f"{out}/{view}.{side}.{r}.json")) for r in range(1, rounds + 1)]
        for run in runs:
            run["phases_ms"]["cpu"] = {"median": run["cpu_ms_per_frame"]}
        med = [statistics.median(run["phases_ms"][k]["median"] for run in runs) for k in keys]
        print(f"{view:10} {side:6}  " + "  ".join(f"{m:11.2f}" for m in med))
loads = [float(l) for l in open(f"{out}/load")]
print(f"load average during the runs: {min(loads):.2f} .. {max(loads):.2f}")
PY
