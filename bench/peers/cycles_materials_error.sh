#!/usr/bin/env bash
# Equal error on the `materials` scene, Radiant against Cycles (cycles_materials.py). The two
# images differ by model (Cycles' Principled BSDFs only approximate Radiant's materials), so each
# renderer is judged against ITS OWN converged image: the RMSE of a render at SPPS samples (over
# SEEDS) against that renderer's REF_SPP render, divided by the reference's mean luminance
# (relative RMSE). Fitting relRMSE = c spp^-b per renderer gives the samples each needs for a
# given error, and with each one's measured samples/s (the renders of this run) the time each
# needs to reach the same relative RMSE: their ratio is the speed ratio at equal error.
#   bench/peers/cycles_materials_error.sh [RADIANT_BINARY] [OUTDIR]
# Environment: SIZE (450x188), REF_SPP (2048), CYCLES_REF_SPP (REF_SPP), SPPS ("16 32 64 128"),
# SEEDS ("1 2"), THREADS (2). Box pixel filter and 64 bounces for both. The references keep
# noise of their own: against a reference of N samples an n-sample render's RMSE is inflated by
# sqrt(1 + n/N) (3% at n = N/16) for either renderer alike; the summary also prints it removed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
radiant=${1:-$here/../../build/radiant}
out=${2:-/tmp/radiant-cycles-materials-error}
size=${SIZE:-450x188}; ref_spp=${REF_SPP:-2048}; cycles_ref_spp=${CYCLES_REF_SPP:-$ref_spp}
spps=${SPPS:-"16 32 64 128"}; seeds=${SEEDS:-"1 2"}; threads=${THREADS:-2}
mkdir -p "$out"
tsv=$out/error.tsv

rad() {  # spp seed file -> seconds of trace::render
  "$radiant" render materials --renderer path --size "$size" --spp "$1" --seed "$2" --filter box \
    --threads "$threads" -o "$3" 2>&1 | sed -n 's/.*render \([0-9.]*\) ms.*/\1/p' | awk '{print $1 / 1000}'
}
cyc() {  # spp seed file -> seconds around render()
  blender -b --factory-startup --python "$here/cycles_materials.py" -- --size "$size" --spp "$1" --seed "$2" \
    --threads "$threads" --filter box --out "$3" 2>/dev/null | sed -n 's/^{"peer".*"seconds": \([0-9.]*\),.*/\1/p'
}
metrics() {  # test ref -> "rmse mean_relative_error ref_mean_luminance"
  "$radiant" compare "$1" "$2" | awk '/^rmse/ {r = $2} /^mean_relative_error/ {m = $2} /^mean_luminance/ {l = $3}
                                      END {print r, m, l}'
}

echo "materials, ${size}, references ${ref_spp} (Radiant) / ${cycles_ref_spp} (Cycles) spp; $(date -u '+%F %T') UTC"
rref=$out/radiant_ref_${ref_spp}.exr
if [ ! -f "$rref" ]; then s=$(rad "$ref_spp" 12345 "$rref"); echo "radiant reference: ${s} s"; fi
cref=$out/cycles_ref_${cycles_ref_spp}.exr
if [ ! -f "$cref" ]; then s=$(cyc "$cycles_ref_spp" 12345 "$cref"); echo "cycles reference: ${s} s"; fi
echo "== converged Cycles vs converged Radiant (the models' difference, not noise)"
"$radiant" compare "$cref" "$rref" -d "$out/diff_cycles_vs_radiant.png"

printf 'renderer\tspp\tseed\tseconds\trmse\tmean_rel\tref_lum\n' > "$tsv"
for spp in $spps; do
  for seed in $seeds; do
    s=$(rad "$spp" "$seed" "$out/radiant_${spp}_$seed.exr")
    printf 'radiant\t%s\t%s\t%s\t%s\n' "$spp" "$seed" "$s" "$(metrics "$out/radiant_${spp}_$seed.exr" "$rref" | tr ' ' '\t')" >> "$tsv"
    s=$(cyc "$spp" "$seed" "$out/cycles_${spp}_$seed.exr")
    printf 'cycles\t%s\t%s\t%s\t%s\n' "$spp" "$seed" "$s" "$(metrics "$out/cycles_${spp}_$seed.exr" "$cref" | tr ' ' '\t')" >> "$tsv"
  done
done

python3 - "$tsv" "$size" "$ref_spp" "$cycles_ref_spp" <<'EOF'
import math, statistics, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])][1:]
w, h = (int(v) for v in sys.argv[2].split("x"))
pixels = w * h
ref = {"radiant": int(sys.argv[3]), "cycles": int(sys.argv[4])}
table, fit, rate = {}, {}, {}
for name in ("radiant", "cycles"):
    mine = [r for r in rows if r[0] == name]
    spps = sorted({int(r[1]) for r in mine})
    pts = []
    for n in spps:
        rs = [r for r in mine if int(r[1]) == n]
        rmse = math.sqrt(statistics.mean(float(r[4]) ** 2 for r in rs))  # RMS over seeds
        lum = float(rs[0][6])
        rel = rmse / lum
        rel_clean = rel * math.sqrt(ref[name] / (ref[name] + n))  # the reference's own noise removed
        table[name, n] = (statistics.mean(float(r[3]) for r in rs), rmse, rel, rel_clean,
                          statistics.mean(float(r[5]) for r in rs))
        pts.append((math.log(n), math.log(rel_clean)))
    mx, my = statistics.mean(p[0] for p in pts), statistics.mean(p[1] for p in pts)
    b = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
    fit[name] = (my - b * mx, b)  # log rel = a + b log spp
    # seconds = t0 + spp / (rate / pixels): the marginal rate, and the fixed cost (scene sync,
    # BVH) apart, by least squares over every render of the series.
    xs, ys = [int(r[1]) for r in mine], [float(r[3]) for r in mine]
    sx, sy = statistics.mean(xs), statistics.mean(ys)
    slope = sum((x - sx) * (y - sy) for x, y in zip(xs, ys)) / sum((x - sx) ** 2 for x in xs)
    rate[name] = (pixels / slope, sy - slope * sx)  # samples/s, t0
print("renderer  spp   seconds  rmse       relRMSE   relRMSE(ref noise removed)  mean rel. error")
for (name, n), (s, rmse, rel, clean, mrel) in sorted(table.items()):
    print(f"{name:8s} {n:5d}  {s:7.3f}  {rmse:.5f}  {rel:.5f}   {clean:.5f}                     {mrel:.5f}")
for name in ("radiant", "cycles"):
    a, b = fit[name]
    print(f"{name}: relRMSE = {math.exp(a):.4f} spp^{b:.3f}; {rate[name][0] / 1e6:.4f} Msamples/s marginal "
          f"+ {rate[name][1]:.3f} s fixed per render (least squares over the series)")
print("equal relative RMSE (ref noise removed): samples and seconds each renderer needs")
for n in sorted({int(r[1]) for r in rows if r[0] == "radiant"}):
    target = table["radiant", n][3]
    need = {name: math.exp((math.log(target) - fit[name][0]) / fit[name][1]) for name in fit}
    secs = {name: need[name] * pixels / rate[name][0] for name in fit}
    total = {name: secs[name] + rate[name][1] for name in fit}
    print(f"  relRMSE {target:.5f} (Radiant at {n} spp): Radiant {need['radiant']:.1f} spp {secs['radiant']:.2f} s, "
          f"Cycles {need['cycles']:.1f} spp {secs['cycles']:.2f} s -> Radiant {secs['cycles'] / secs['radiant']:.2f}x "
          f"faster (samples/s {rate['radiant'][0] / rate['cycles'][0]:.2f}x x samples {need['cycles'] / need['radiant']:.2f}); "
          f"with the fixed costs {total['cycles'] / total['radiant']:.2f}x")
EOF
