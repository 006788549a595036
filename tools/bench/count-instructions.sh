#!/bin/bash
# Instructions per call of one bench body, counted by valgrind (cachegrind, no cache simulation) on the bench file
# bundled as the library ships (rolldown, one ES module): deterministic to ~0.1 %, so two trees can be compared on a
# loaded machine where wall-clock benchmarks cannot. Runs the body N1 and N2 times and prints
# (I(N2) − I(N1)) / (N2 − N1), which removes start-up and module evaluation.
#   tools/bench/count-instructions.sh <tree> <bench name, e.g. mooring> <part of the bench's name> [N1] [N2]
# Needs valgrind. Example: compare two commits' 8-line mooring loads:
#   git worktree add /tmp/old <commit>; ln -s "$PWD/node_modules" /tmp/old/node_modules
#   tools/bench/count-instructions.sh /tmp/old mooring 8-line; tools/bench/count-instructions.sh . mooring 8-line
set -euo pipefail
tree=$(cd "$1" && pwd); name=$2; only=$3; n1=${4:-2000}; n2=${5:-12000}
here=$(cd "$(dirname "$0")" && pwd)
# bundled into the tree's bench/ so the bench's relative data paths still resolve
src="$tree/bench/.count-$name.ts"; out="$tree/bench/.count-$name.mjs"
trap 'rm -f "$src" "$out"' EXIT
sed "s#from 'vitest'#from '$here/vitest-shim.ts'#" "$tree/bench/$name.bench.ts" > "$src"
"$here/../../node_modules/.bin/rolldown" "$src" -o "$out" -f esm --platform node -e three,numeric > /dev/null
count() { BENCH_ONLY="$only" N=$1 valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null node --single-threaded "$out" 2>&1 | sed -n 's/.*I *refs: *//p' | tr -d ,; }
a=$(count "$n1"); b=$(count "$n2")
echo "$name / $only: $(( (b - a) / (n2 - n1) )) instructions per call ($tree)"
