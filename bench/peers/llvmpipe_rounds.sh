#!/usr/bin/env bash
# Radiant's rasterizer against Mesa's llvmpipe on the 1M-triangle sphere at 1920x1080, Gouraud,
# no anti-aliasing, no shadows, 2 threads, in alternating rounds: each round runs Radiant's
# raster_bench (each frame from scratch, and steady state with a RasterContext) and
# osmesa_sphere with glibc's default malloc and with malloc trimming and mmap thresholds set
# high ("tuned": freed memory is kept, so frames reuse it), medians of FRAMES frames each.
#   bench/peers/llvmpipe_rounds.sh [ROUNDS] [BUILD_DIR]
set -euo pipefail
rounds=${1:-3}
build=${2:-build}
frames=${FRAMES:-10}
bench=$build/bench/raster_bench
peer=$build/bench/osmesa_sphere
[ -x "$peer" ] || { echo "no $peer: apt-get install libosmesa6-dev, then cmake again" >&2; exit 1; }
tuned="MALLOC_TRIM_THRESHOLD_=4294967295 MALLOC_MMAP_THRESHOLD_=4294967295 MALLOC_TOP_PAD_=1073741824"
echo "# $(date -u '+%F %T') UTC; $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
printf 'round\tradiant_ms\tradiant_steady_ms\tllvmpipe_ms\tllvmpipe_tuned_ms\n'
for r in $(seq "$rounds"); do
  radiant=$("$bench" --benchmark_filter='^sphere1M_1920x1080(_steady)?/gouraud/threads:2/' \
              --benchmark_repetitions="$frames" --benchmark_report_aggregates_only=true 2>/dev/null |
            awk '/_median/ { print $2 }' | paste -sd' ')
  set -- $radiant
  llvm=$(LP_NUM_THREADS=2 "$peer" "$frames" 2 | awk '/median/ { print $3 }')
  llvm_tuned=$(env $tuned LP_NUM_THREADS=2 "$peer" "$frames" 2 | awk '/median/ { print $3 }')
  printf '%s\t%s\t%s\t%s\t%s\n' "$r" "$1" "$2" "$llvm" "$llvm_tuned"
done
