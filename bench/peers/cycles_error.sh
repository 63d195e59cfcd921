#!/usr/bin/env bash
# Error at equal samples, Radiant vs Cycles, against a converged Radiant reference; and the
# converged Cycles image against the same reference (an independent check of both renderers).
#   bench/peers/cycles_error.sh [RADIANT_BINARY] [OUTDIR]
# Environment: SIZE (256), REF_SPP (4096), CYCLES_REF_SPP (1024), SPPS ("16 64"), THREADS (2).
# Both renderers use a box pixel filter (Radiant --filter box, Cycles BOX width 1), so the only
# differences left are noise and any real disagreement in transport.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
radiant=${1:-build/radiant}
out=${2:-/tmp/radiant-cycles-error}
size=${SIZE:-256}; ref_spp=${REF_SPP:-4096}; cycles_ref_spp=${CYCLES_REF_SPP:-1024}
spps=${SPPS:-"16 64"}; threads=${THREADS:-2}
mkdir -p "$out"
cycles() {  # spp file
  blender -b --factory-startup --python "$here/cycles_cornell.py" -- --size "$size" --spp "$1" \
    --threads "$threads" --filter box --out "$2" 2>/dev/null | grep '^{"peer"'
}
rad() {  # spp file seed
  "$radiant" render cornell --renderer path --size "${size}x${size}" --spp "$1" --seed "$3" \
    --filter box --sampler sobol --max-depth 64 --threads "$threads" -q -o "$2"
}
ref=$out/radiant_ref_${ref_spp}.exr
[ -f "$ref" ] || { echo "reference: radiant $ref_spp spp ${size}x${size}"; time rad "$ref_spp" "$ref" 12345; }
cref=$out/cycles_ref_${cycles_ref_spp}.exr
[ -f "$cref" ] || { echo "cycles $cycles_ref_spp spp"; cycles "$cycles_ref_spp" "$cref"; }
echo "== converged Cycles ($cycles_ref_spp spp) vs Radiant reference ($ref_spp spp)"
"$radiant" compare "$cref" "$ref" -d "$out/diff_cycles_ref.png"
for spp in $spps; do
  rad "$spp" "$out/radiant_$spp.exr" 0
  cycles "$spp" "$out/cycles_$spp.exr"
  echo "== Radiant $spp spp vs reference"; "$radiant" compare "$out/radiant_$spp.exr" "$ref"
  echo "== Cycles $spp spp vs reference"; "$radiant" compare "$out/cycles_$spp.exr" "$ref"
done
