#!/usr/bin/env bash
# Radiosity side by side with POV-Ray 3.7's (Debian `povray`) on the built-in Cornell box: the
# time of each and each surface's mean against Radiant's path tracer (the reference), through
# `radiant compare --surfaces cornell`. POV-Ray renders the box of bench/peers/povray_cornell.py,
# lit by its radiosity alone (the lamp an emitting polygon, no light_source).
#   bench/peers/povray_radiosity.sh [RADIANT_BINARY] [OUTDIR]
# Environment: SIZE (256), THREADS (2), REF_SPP (1024), POV_COUNTS ("200 1600").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
radiant=${1:-$here/../../build/radiant}
out=${2:-/tmp/radiant-povray-radiosity}
size=${SIZE:-256}; threads=${THREADS:-2}; ref_spp=${REF_SPP:-1024}; counts=${POV_COUNTS:-"200 1600"}
mkdir -p "$out"
command -v povray > /dev/null || { echo "povray is not installed: apt-get install --no-install-recommends povray" >&2; exit 1; }

seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > "$out/last.log" 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
surfaces() {  # image -> "surface=ratio ..." against the path-traced reference
  "$radiant" compare "$1" "$out/path.exr" --surfaces cornell |
    awk -F'"' '/^surface/ { n = $2; split($3, f, " "); r = f[length(f)]; gsub(" ", "_", n); printf "%s=%s ", n, r }'
}

echo "# Cornell box ${size}x${size}, ${threads} threads; $(date -u '+%F %T') UTC; load $(cut -d' ' -f1-3 /proc/loadavg)"
[ -f "$out/path.exr" ] || "$radiant" render cornell --renderer path --spp "$ref_spp" --size "${size}x${size}" --filter box \
  --threads "$threads" -o "$out/path.exr" -q
printf 'renderer\tseconds\tper-surface ratio to the path tracer (mean luminance)\n'
for display in gouraud gather; do
  s=$(seconds "$radiant" render cornell --renderer radiosity --solver hierarchical --display "$display" --size "${size}x${size}" \
      --threads "$threads" -o "$out/hr_$display.exr")
  printf 'radiant hierarchical (%s)\t%s\t%s\n' "$display" "$s" "$(surfaces "$out/hr_$display.exr")"
done
s=$(seconds "$radiant" render cornell --renderer radiosity --size "${size}x${size}" --threads "$threads" -o "$out/progressive.exr")
printf 'radiant progressive (gouraud)\t%s\t%s\n' "$s" "$(surfaces "$out/progressive.exr")"
for count in $counts; do
  python3 "$here/povray_cornell.py" --count "$count" > "$out/box_$count.pov"
  s=$(seconds povray -D "+I$out/box_$count.pov" "+O$out/pov_$count.exr" +FE "+W$size" "+H$size" "+WT$threads" +A0.1 +R3 -V)
  printf 'povray radiosity count %s\t%s\t%s\n' "$count" "$s" "$(surfaces "$out/pov_$count.exr")"
done
