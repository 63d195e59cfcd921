#!/usr/bin/env bash
# How hierarchical radiosity with clusters grows with the number of input triangles: the
# built-in Cornell box with its tall block replaced by a uv sphere of radius 120 (resolutions
# 16 to 128: 248 to 16,256 input triangles, element size 64), hierarchical and, where it ends in
# reasonable time, progressive beside it. One line per run, TSV: triangles, elements, links,
# solve seconds, peak RSS.
#   bench/radiosity_clusters.sh [RADIANT_BINARY] [THREADS] > clusters.tsv
# Environment: RESOLUTIONS ("16 32 64 128"), PROGRESSIVE_RESOLUTIONS ("32 64").
set -euo pipefail
radiant=${1:-build/radiant}
threads=${2:-2}
resolutions=${RESOLUTIONS:-"16 32 64 128"}
progressive_resolutions=${PROGRESSIVE_RESOLUTIONS:-"32 64"}
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

scene() {  # resolution -> scene file
  python3 - "$here/../scenes/builtin/cornell.json" "$1" "$out/ball$1.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
s["objects"] = [o for o in s["objects"] if o["name"] != "tall block"]
s["objects"].append({"name": "ball", "shape": "sphere", "center": [370, 120, 380], "radius": 120,
                     "kind": "uv", "resolution": int(sys.argv[2]), "material": "white"})
json.dump(s, open(sys.argv[3], "w"))
EOF
  echo "$out/ball$1.json"
}

run() {  # solver resolution -> "triangles elements links solve_seconds peak_rss_mib"
  local log=$out/log file
  file=$(scene "$2")
  /usr/bin/time -f 'rss %M' "$radiant" render "$file" --renderer radiosity --solver "$1" --threads "$threads" \
    --size 64x64 -o "$out/x.png" > "$log" 2>&1
  awk '/elements,/ { for (i = 1; i <= NF; ++i) { if ($(i + 1) == "elements,") e = $i; if ($(i + 1) == "links,") l = $i;
                                                 if ($i == "solve") s = $(i + 1); if ($(i + 1) == "triangles:") t = $i } }
       /^rss/ { r = $2 / 1024 } END { printf "%s\t%s\t%s\t%s\t%.1f\n", t, e, (l == "" ? "-" : l), s, r }' "$log"
}

echo "# $(date -u '+%F %T') UTC, $(nproc) cores, threads $threads"
printf 'solver\tresolution\ttriangles\telements\tlinks\tsolve_s\tpeak_rss_mib\n'
for r in $resolutions; do printf 'hierarchical\t%s\t%s\n' "$r" "$(run hierarchical "$r")"; done
for r in $progressive_resolutions; do printf 'progressive\t%s\t%s\n' "$r" "$(run progressive "$r")"; done
