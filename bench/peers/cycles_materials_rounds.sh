#!/usr/bin/env bash
# Same-round samples/s of the path-traced built-in `materials` scene, Radiant against Blender
# Cycles' Principled BSDF approximations of its materials (cycles_materials.py): each round runs
# `radiant render materials --renderer path` and then Cycles, both at THREADS threads, box pixel
# filter, 64 bounces, same size and spp, and prints both rates and the Radiant/Cycles ratio; the
# medians over the rounds at the end. The machine's speed drifts, so compare within a round.
#   bench/peers/cycles_materials_rounds.sh [ROUNDS] [RADIANT_BINARY]     (3, build/radiant)
# Environment: SIZE (450x188), SPP (128), THREADS (2), OUT (/tmp/radiant-cycles-materials).
#
# Radiant's rate is its own summary line's: samples / the seconds of trace::render (Embree's BVH
# build and the sampling; the scene's load, ~0.1 s of parsing, tessellation and tables, and the
# EXR write excluded), the interval Cycles' rate covers too (time around bpy.ops.render.render():
# scene sync, shaders, BVH and sampling). Also printed: Radiant with its load counted, and both
# per CPU-second (Radiant: the whole process's user + sys time, load and write included;
# Cycles: the process's CPU time around render()), the figure a busy machine disturbs least.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rounds=${1:-3}
radiant=${2:-$here/../../build/radiant}
size=${SIZE:-450x188}; spp=${SPP:-128}; threads=${THREADS:-2}
out=${OUT:-/tmp/radiant-cycles-materials}
mkdir -p "$out"
pixels=$(( ${size%x*} * ${size#*x} ))
log=$out/rounds.tsv
printf 'round\tradiant_msps\tradiant_msps_with_load\tradiant_mspcpus\tcycles_msps\tcycles_mspcpus\tratio\tratio_cpu\n' > "$log"

rad() {  # -> "render_msps with_load_msps per_cpu_msps"
  local t
  t=$( { /usr/bin/time -f 'CPU %U %S' "$radiant" render materials --renderer path --size "$size" --spp "$spp" \
          --threads "$threads" --filter box --seed 0 -o "$out/radiant_round.exr"; } 2>&1 )
  python3 - "$pixels" "$spp" "$t" <<'EOF'
import re, sys
pixels, spp, text = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
m = re.search(r"load ([0-9.]+) ms, render ([0-9.]+) ms", text)
c = re.search(r"CPU ([0-9.]+) ([0-9.]+)", text)
if not m or not c:
    sys.exit("radiant did not print its summary:\n" + text)
load, render = float(m.group(1)) / 1e3, float(m.group(2)) / 1e3
cpu = float(c.group(1)) + float(c.group(2))
n = pixels * spp / 1e6
print(f"{n / render:.4f} {n / (load + render):.4f} {n / cpu:.4f}")
EOF
}
cyc() {  # -> "msps per_cpu_msps"
  blender -b --factory-startup --python "$here/cycles_materials.py" -- --size "$size" --spp "$spp" \
    --threads "$threads" --filter box --repeat 1 --out "$out/cycles_round.exr" 2>/dev/null |
    python3 -c '
import json, sys
for line in sys.stdin:
    if line.startswith("{\"peer\""):
        d = json.loads(line); print(d["msamples_per_s"], d["msamples_per_cpu_s"])'
}

echo "materials scene, ${size}, ${spp} spp, ${threads} threads, box filter; $(date -u '+%F %T') UTC; load $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; ++r)); do
  read -r rs rl rc < <(rad)
  read -r cs cc < <(cyc)
  ratio=$(python3 -c "print(f'{$rs / $cs:.2f}')")
  ratio_cpu=$(python3 -c "print(f'{$rc / $cc:.2f}')")
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$r" "$rs" "$rl" "$rc" "$cs" "$cc" "$ratio" "$ratio_cpu" >> "$log"
  echo "round $r: radiant $rs Msamples/s ($rl with load, $rc per CPU-s) | cycles $cs ($cc per CPU-s) | radiant/cycles ${ratio}x (${ratio_cpu}x per CPU-s) | load $(cut -d' ' -f1 /proc/loadavg)"
done
python3 - "$log" <<'EOF'
import statistics, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
head, rows = rows[0], rows[1:]
med = {h: statistics.median(float(r[i]) for r in rows) for i, h in enumerate(head) if i}
print("medians: radiant %.4f Msamples/s (%.4f with load, %.4f per CPU-s) | cycles %.4f (%.4f per CPU-s) | "
      "radiant/cycles %.2fx (%.2fx per CPU-s; ratio of medians %.2fx)" % (
          med["radiant_msps"], med["radiant_msps_with_load"], med["radiant_mspcpus"], med["cycles_msps"],
          med["cycles_mspcpus"], med["ratio"], med["ratio_cpu"], med["radiant_msps"] / med["cycles_msps"]))
EOF
