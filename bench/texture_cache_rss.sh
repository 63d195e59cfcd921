#!/bin/sh
# The texture cache's memory bound (issue 15): a scene referencing about 4x more texture data
# than the --texture-cache limit must render with a peak RSS of at most limit + 300 MB.
#
# Makes, in a scratch folder, TEXTURES PNG images of SIDE x SIDE noise (every texel differs,
# so no tile is like another) and a JSON scene of a 4 x 4 wall of quads, each with its own
# image, filtered bilinearly so that lookups read the finest level (the largest: a trilinear
# lookup of a distant quad would read only small coarse levels; FILTER=trilinear shows that
# case). In memory each pyramid takes
# SIDE^2 x 12 bytes x 4/3: 16 images of 2048^2 come to 1074 MB, 4.2x a 256 MB limit.
# Renders it with /usr/bin/time -v, with and without the limit, and reports the peak RSS
# against limit + 300 MB (286 MiB) and the render times. Exits 1 when the bound is not met or
# the two images differ.
#
#   bench/texture_cache_rss.sh                      # build/radiant, 256 MB, 16 x 2048^2
#   RADIANT=path/to/radiant LIMIT_MB=128 bench/texture_cache_rss.sh
#
# The backing file goes to $TMPDIR (else /tmp): on a tmpfs it would live in memory, outside
# the process's RSS but not outside the machine's memory.
set -eu
RADIANT=${RADIANT:-build/radiant}
LIMIT_MB=${LIMIT_MB:-256}
TEXTURES=${TEXTURES:-16}
SIDE=${SIDE:-2048}
FILTER=${FILTER:-bilinear}
ARGS=${ARGS:---renderer path --spp 4 --size 1024x1024}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work" "$TEXTURES" "$SIDE" "$FILTER" <<'EOF'
import json, os, struct, sys, zlib
work, count, side, filter = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]

def png(path, side):
    # 8-bit RGB, every row filter 0, random bytes: incompressible, so stored fast (level 1).
    rows = b"".join(b"\0" + os.urandom(side * 3) for _ in range(side))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", side, side, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows, 1)) + chunk(b"IEND", b""))

grid = 4
textures, materials, objects = {}, {}, []
for i in range(count):
    png(os.path.join(work, f"t{i}.png"), side)
    textures[f"t{i}"] = {"type": "image", "file": f"t{i}.png", "filter": filter}
    materials[f"m{i}"] = {"type": "lambert", "albedo": f"t{i}"}
    x, y = i % grid, i // grid
    objects.append({"shape": "quad", "center": [x - (grid - 1) / 2, y - (grid - 1) / 2, 0], "size": 0.98,
                    "normal": [0, 0, 1], "material": f"m{i}"})
scene = {"camera": {"position": [0, 0, 5.2], "look_at": [0, 0, 0], "fov": 45},
         "render": {"width": 1024, "height": 1024},
         "textures": textures, "materials": materials,
         "lights": [{"type": "sky", "radiance": 1}], "objects": objects}
with open(os.path.join(work, "scene.json"), "w") as f:
    json.dump(scene, f)
EOF

# Peak RSS (MiB), wall time, and radiant's own load and render times of one render; its
# image is kept to compare.
measure() {
  out=$1
  shift
  /usr/bin/time -v "$RADIANT" render "$work/scene.json" -o "$work/$out" "$@" $ARGS 2> "$work/time.txt"
  rss_kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")
  times=$(sed -n 's/.*: load \([0-9.]*\) ms, render \([0-9.]*\) ms.*/load_ms=\1 render_ms=\2/p' "$work/time.txt")
  echo "$((rss_kb / 1024)) $wall $times"
}

data_mb=$(python3 -c "print(round($TEXTURES * $SIDE * $SIDE * 12 * 4 / 3 / 2**20))")
echo "scene: $TEXTURES textures of ${SIDE}x$SIDE ($FILTER), $data_mb MiB of pyramids in memory; render: $ARGS"
set -- $(measure limited.png --texture-cache "$LIMIT_MB")
limited_rss=$1
bound=$((LIMIT_MB + 286))  # MiB: 300 MB
echo "--texture-cache $LIMIT_MB: peak RSS $1 MiB (bound $bound MiB), wall $2, $3 $4"
set -- $(measure unlimited.png)
echo "no limit:           peak RSS $1 MiB, wall $2, $3 $4"
if cmp -s "$work/limited.png" "$work/unlimited.png"; then echo "images: identical"; else echo "images: DIFFER"; exit 1; fi
if [ "$limited_rss" -le "$bound" ]; then echo "bound met"; else echo "bound NOT met"; exit 1; fi
