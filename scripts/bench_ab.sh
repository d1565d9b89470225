#!/bin/bash
# Side-by-side timing of two or more builds of one Google Benchmark executable:
#   scripts/bench_ab.sh FILTER ROUNDS BIN_A BIN_B ...
# For each benchmark matching FILTER (names from BIN_A), runs every binary in turn, ROUNDS times
# (each run: 2 repetitions of --benchmark_min_time=0.2), so that drift of the machine's speed hits
# all binaries alike; prints per benchmark and binary the min and the median cpu time in ms.
# On a shared machine, run it alone on a core (e.g. `taskset -c 1`, everything else pinned to the
# other cores): without that, alternated runs on a small shared VM spread too widely to compare
# within a few per cent. Counters named *_ms (per-stage times) are printed too, as medians.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 FILTER ROUNDS BIN..." >&2; exit 2; }
filter=$1 rounds=$2
shift 2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
names=$("$1" --benchmark_list_tests --benchmark_filter="$filter")
for r in $(seq "$rounds"); do
  for n in $names; do
    i=0
    for b in "$@"; do
      i=$((i + 1))
      "$b" --benchmark_filter="^${n}\$" --benchmark_min_time=0.2 --benchmark_repetitions=2 \
        --benchmark_format=json > "$out/$r.$(echo "$n" | tr '/:' '__').$i.json" 2>/dev/null
    done
  done
done
python3 - "$out" "$@" <<'PY'
import collections, glob, json, statistics, sys
out, bins = sys.argv[1], sys.argv[2:]
runs = collections.defaultdict(list)
stages = collections.defaultdict(lambda: collections.defaultdict(list))  # *_ms counters
for f in glob.glob(out + "/*.json"):
    i = int(f.split(".")[-2]) - 1
    for b in json.load(open(f))["benchmarks"]:
        if b.get("run_type") == "iteration":
            scale = {"ms": 1, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
            runs[(b["run_name"], i)].append(b["cpu_time"] * scale)
            for k, v in b.items():
                if k.endswith("_ms"):
                    stages[(b["run_name"], i)][k].append(v)
for (name, i), v in sorted(runs.items()):
    print(f"{name:40s} {bins[i]:30s} min {min(v):9.3f} ms  median {statistics.median(v):9.3f}  n {len(v)}")
    if stages[(name, i)]:
        print(" " * 41 + "  ".join(f"{k} {statistics.median(c):.3f}"
                                   for k, c in sorted(stages[(name, i)].items())) + "  (medians)")
PY
