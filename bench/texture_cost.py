#!/usr/bin/env python3
"""The cost of texturing (issue 15): the Cornell box with every wall image-textured and
the tall block normal-mapped (the issue's scene, "textured"), and the harsher variant where
every white surface is normal-mapped too ("all-mapped"), against the same box with the
images' mean colours ("plain"), rendered alternately by the path tracer (samples/s) and the
rasterizer (render time), one thread.

usage: bench/texture_cost.py [RADIANT_BINARY] [ROUNDS]
  ROUNDS 0 writes the scenes (to $TEXTURE_COST_DIR if set), prints their folder and stops.
"""
import json, math, os, re, statistics, struct, subprocess, sys, tempfile, zlib

radiant = sys.argv[1] if len(sys.argv) > 1 else "build/radiant"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3


def write_png(path, width, height, pixel):
    """An 8-bit RGB PNG; pixel(x, y) gives bytes (r, g, b)."""
    rows = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


def wall(x, y):  # plaster-like variation, read raw: 0.75 +- 0.2, so that no wall reflects more than it receives
    v = 0.75 + 0.12 * math.sin(x * 0.11) * math.sin(y * 0.07) + 0.08 * math.sin((x + 2 * y) * 0.031)
    c = int(255 * max(0.0, min(1.0, v)))
    return (c, c, c)


def bumps(x, y):  # a raw normal map of round bumps, 16 per side
    u, v = (x % 32) / 32 - 0.5, (y % 32) / 32 - 0.5
    nx, ny = -u * 1.2, -v * 1.2
    nz = math.sqrt(max(0.0, 1 - nx * nx - ny * ny))
    return tuple(int(255 * (c + 1) / 2) for c in (nx, ny, nz))


def render(scene, args):
    out = subprocess.run([radiant, "render", scene, "--threads", "1", "-o", os.devnull + ".png"] + args,
                         capture_output=True, text=True)
    return out.stderr


def main():
    tmp = os.environ.get("TEXTURE_COST_DIR") or tempfile.mkdtemp(prefix="radiant-texture-cost-")
    os.makedirs(tmp, exist_ok=True)
    write_png(os.path.join(tmp, "wall.png"), 512, 512, wall)
    write_png(os.path.join(tmp, "bumps.png"), 512, 512, bumps)
    base = json.loads(subprocess.run([radiant, "show-scene", "cornell"], capture_output=True, text=True, check=True).stdout)
    plain = json.loads(json.dumps(base))
    textured = json.loads(json.dumps(base))
    textured["textures"] = {"wall": {"type": "image", "file": "wall.png", "raw": True},
                            "bumps": {"type": "image", "file": "bumps.png", "raw": True}}
    # The wall image's mean, so that both scenes reflect alike on average.
    mean = statistics.fmean(wall(x, y)[0] / 255 for x in range(512) for y in range(512))
    for name in ("white", "red", "green"):
        colour = base["materials"][name]["albedo"]
        textured["textures"][name] = {"type": "scale", "a": "wall", "b": [c / mean for c in colour]}
        textured["materials"][name] = {"type": "lambert", "albedo": name}
    all_mapped = json.loads(json.dumps(textured))
    all_mapped["materials"]["white"]["normal_map"] = "bumps"
    textured["materials"]["block"] = {"type": "lambert", "albedo": "white", "normal_map": "bumps"}
    tall = [o for o in textured["objects"] if o.get("name") == "tall block"]
    assert len(tall) == 1, "the Cornell box has one tall block"
    tall[0]["material"] = "block"
    scenes = {"plain": plain, "textured": textured, "all-mapped": all_mapped}
    paths = {}
    for kind, scene in scenes.items():
        paths[kind] = os.path.join(tmp, kind + ".json")
        with open(paths[kind], "w") as f:
            json.dump(scene, f)
    if rounds == 0:
        print(tmp)
        return
    rates = {kind: [] for kind in scenes}
    times = {kind: [] for kind in scenes}
    for _ in range(rounds):
        for kind in scenes:
            log = render(paths[kind], ["--renderer", "path", "--spp", "16", "--size", "256x256"])
            rates[kind].append(float(re.search(r"([0-9.]+) Msamples/s", log).group(1)))
            log = render(paths[kind], ["--renderer", "raster", "--size", "1024x1024"])
            times[kind].append(float(re.search(r"render ([0-9.]+) ms", log).group(1)))
    for kind in scenes:
        print(f"{kind:10s} path {statistics.median(rates[kind]):.3f} Msamples/s {rates[kind]}   "
              f"raster {statistics.median(times[kind]):.1f} ms {times[kind]}")
    for kind in ("textured", "all-mapped"):
        # The ratio of each round's pair, then their median: rounds share the machine's state.
        path_ratio = statistics.median(t / p for t, p in zip(rates[kind], rates["plain"]))
        raster_ratio = statistics.median(p / t for t, p in zip(times[kind], times["plain"]))
        print(f"{kind} / plain: path tracer {path_ratio:.3f} of the samples/s (cost {100 * (1 - path_ratio):.1f}%), "
              f"rasterizer {raster_ratio:.3f} of the speed (cost {100 * (1 / raster_ratio - 1):.1f}% more time)")


if __name__ == "__main__":
    main()
