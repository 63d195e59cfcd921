#!/usr/bin/env bash
# How the hierarchical radiosity solve grows with the element count on the built-in Cornell box:
# solve seconds, links and peak memory for element sizes from 160 to 10 (888 to 227k
# elements; the meshing splits every triangle 2^k x 2^k, so each step is 4x), and the
# progressive solver beside it where it finishes in reasonable time. One line per run, TSV.
#   bench/radiosity_growth.sh [RADIANT_BINARY] [THREADS] > growth.tsv
# Environment: SIZES ("160 80 40 20 10"), PROGRESSIVE_SIZES ("160 80"), TOLERANCE (0.01).
set -euo pipefail
radiant=${1:-build/radiant}
threads=${2:-2}
sizes=${SIZES:-"160 80 40 20 10"}
progressive_sizes=${PROGRESSIVE_SIZES:-"160 80"}
tolerance=${TOLERANCE:-0.01}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {  # solver size -> "elements links solve_seconds peak_rss_mib"
  local log=$out/log
  /usr/bin/time -f 'rss %M' "$radiant" render cornell --renderer radiosity --solver "$1" --element-size "$2" \
    --threads "$threads" --max-elements 4000000 --size 64x64 -o "$out/x.png" $( [ "$1" = hierarchical ] && echo --link-tolerance "$tolerance" ) \
    > "$log" 2>&1
  awk '/elements,/ { for (i = 1; i <= NF; ++i) { if ($(i + 1) == "elements,") e = $i; if ($(i + 1) == "links,") l = $i;
                                                 if ($i == "solve") s = $(i + 1) } }
       /^rss/ { r = $2 / 1024 } END { printf "%s\t%s\t%s\t%.1f\n", e, (l == "" ? "-" : l), s, r }' "$log"
}

echo "# $(date -u '+%F %T') UTC, $(nproc) cores, threads $threads, link tolerance $tolerance"
printf 'solver\telement_size\telements\tlinks\tsolve_s\tpeak_rss_mib\n'
for size in $sizes; do printf 'hierarchical\t%s\t%s\n' "$size" "$(run hierarchical "$size")"; done
for size in $progressive_sizes; do printf 'progressive\t%s\t%s\n' "$size" "$(run progressive "$size")"; done
