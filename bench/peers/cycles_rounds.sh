#!/bin/bash
# Same-round comparison of the path-traced Cornell box (512x512, 16 spp, 64 bounces) with
# Blender Cycles: each round runs trace_bench (every binary given, 2 threads), Cycles (2
# threads), then the same at 1 thread with everything pinned to CPU 0, and prints the rates
# (Msamples/s) and the Radiant/Cycles ratios. The machine's speed drifts over minutes, so only
# ratios within one round mean anything (docs/BENCHMARKS.md).
#   bench/peers/cycles_rounds.sh [ROUNDS] [TRACE_BENCH...]     (default: 3, build/bench/trace_bench)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rounds=${1:-3}
shift || true
benches=("$@")
[ ${#benches[@]} -gt 0 ] || benches=("$here/../../build/bench/trace_bench")

radiant() {  # PIN BINARY THREADS
  $1 "$2" --benchmark_filter="PathCornell512/depth64/threads:$3" 2>&1 | grep -o 'Msamples/s=[0-9.]*' | cut -d= -f2
}
cycles() {  # PIN THREADS
  $1 blender -b --factory-startup --python "$here/cycles_cornell.py" -- --spp 16 --threads "$2" --repeat 1 \
    --filter box 2>&1 | grep -o '"msamples_per_s": [0-9.]*' | cut -d' ' -f2
}
ratio() { python3 -c "print(f'{$1 / $2:.2f}x')"; }

for ((r = 1; r <= rounds; ++r)); do
  for threads in 2 1; do
    pin=""
    [ "$threads" = 1 ] && pin="taskset -c 0"
    rates=()
    for b in "${benches[@]}"; do rates+=("$(radiant "$pin" "$b" "$threads")"); done
    c=$(cycles "$pin" "$threads")
    line="round $r, $threads thread(s): cycles $c"
    for i in "${!benches[@]}"; do line+=" | ${benches[$i]} ${rates[$i]} ($(ratio "${rates[$i]}" "$c"))"; done
    echo "$line"
  done
done
