"""The peer for trace_bench's path-traced Cornell box: Blender Cycles (Debian's blender 3.4).

Builds the scene of scenes/builtin/cornell.json in an empty Blender scene, the same way Radiant
reads it, renders it with Cycles' path tracer on the CPU and prints one JSON line per render:

  blender -b --factory-startup --python bench/peers/cycles_cornell.py -- \
      --spp 16 --threads 2 --repeat 5 --out /tmp/cycles.exr

Scene, as Radiant has it:
  * geometry: every object's quad (triangles (0,1,2), (0,2,3) of its corners, as Radiant's
    make_quad) or triangle list, in the JSON's coordinates (millimetre-like units; no axis
    change: Blender does not care which axis is up). Flat-shaded faces (Radiant interpolates
    angle-weighted normals, which differ only where a measured quad is slightly bent).
  * materials: Lambert = Diffuse BSDF (roughness 0) with the albedo as colour.
  * the light: its own Lambert plus an Emission shader with colour = the JSON's radiance and
    Strength 1, on the front face only (Backfacing mixes in black), as Radiant's one-sided area
    light. Cycles' Emission on a surface with Strength 1 gives radiance = colour (W sr^-1 m^-2,
    no 1/pi factor): checked by the script's --probe-light and by comparing converged images.
  * camera: pinhole at the JSON's position looking at look_at with up, sensor fit VERTICAL and
    the vertical field of view; clipping widened so nothing in the box is clipped.
  * world: black (the box is open at the front; Radiant has no sky there).
Integrator: path tracing, max bounces 64 for total/diffuse/glossy/transmission/transparent,
caustics on, no clamping, light threshold 0, no adaptive sampling, no denoiser, Cycles' default
sampling pattern; 3.4 has no light tree. Pixel filter: --filter box (width 1: the pixel, as
Radiant's box filter), gaussian or blackman-harris with --filter-width (Cycles' default is
Blackman-Harris 1.5; Radiant's default is a tent of radius 1, which neither matches exactly).
Colour management: view transform Standard, look None, exposure 0, gamma 1; the EXR is linear
float (32-bit), as Radiant's.

Timing: wall-clock seconds around bpy.ops.render.render() (Blender's start-up and the EXR write
excluded; scene sync and BVH build included, a few ms for 36 triangles; Cycles' own "Time:"
progress lines go to stdout as well). samples/s = width*height*spp / s; samples per CPU-second
uses the process's CPU time over the same interval (all threads), the figure a busy shared
machine disturbs least.
"""

import argparse
import json
import os
import sys
import time

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycles_common import add_camera, black_world, clear_scene, configure  # noqa: E402


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(prog="cycles_cornell.py")
    p.add_argument("--scene", default=os.path.join(here, "..", "..", "scenes", "builtin", "cornell.json"))
    p.add_argument("--spp", type=int, default=16)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--size", type=int, default=512, help="width = height")
    p.add_argument("--max-bounces", type=int, default=64)
    p.add_argument("--filter", choices=["box", "gaussian", "blackman-harris"], default="box")
    p.add_argument("--filter-width", type=float, default=None, help="pixels (box: 1)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--repeat", type=int, default=1, help="renders in this session (timed each)")
    p.add_argument("--out", default="", help="EXR to write (the last render)")
    p.add_argument("--probe-light", action="store_true",
                   help="also print the mean of the pixels that see the light directly")
    return p.parse_args(argv)



def diffuse_material(name, albedo, emission=None):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    for n in list(nt.nodes):
        nt.nodes.remove(n)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    out.target = "CYCLES"
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*albedo, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    shader = diffuse.outputs["BSDF"]
    if emission is not None:
        emit = nt.nodes.new("ShaderNodeEmission")
        emit.inputs["Color"].default_value = (*emission, 1.0)
        emit.inputs["Strength"].default_value = 1.0
        black = nt.nodes.new("ShaderNodeEmission")
        black.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
        black.inputs["Strength"].default_value = 0.0
        geometry = nt.nodes.new("ShaderNodeNewGeometry")
        front_only = nt.nodes.new("ShaderNodeMixShader")  # fac 1 on back faces: black
        nt.links.new(geometry.outputs["Backfacing"], front_only.inputs["Fac"])
        nt.links.new(emit.outputs["Emission"], front_only.inputs[1])
        nt.links.new(black.outputs["Emission"], front_only.inputs[2])
        add = nt.nodes.new("ShaderNodeAddShader")
        nt.links.new(shader, add.inputs[0])
        nt.links.new(front_only.outputs["Shader"], add.inputs[1])
        shader = add.outputs["Shader"]
    nt.links.new(shader, out.inputs["Surface"])
    return mat


def as_rgb(v):
    return (float(v),) * 3 if isinstance(v, (int, float)) else tuple(float(c) for c in v)


def build_scene(desc):
    scene = bpy.context.scene
    materials = {}
    for name, m in desc["materials"].items():
        if m.get("type", "lambert") != "lambert":
            raise SystemExit(f"cycles_cornell.py: material {name}: only lambert is mapped")
        materials[name] = as_rgb(m["albedo"])
    for i, obj in enumerate(desc["objects"]):
        if obj["shape"] == "quad":
            verts = [tuple(c) for c in obj["corners"]]
            faces = [(0, 1, 2), (0, 2, 3)]
        elif obj["shape"] == "triangles":
            verts = [tuple(c) for c in obj["positions"]]
            faces = [tuple(t) for t in obj["indices"]]
        else:
            raise SystemExit(f"cycles_cornell.py: shape {obj['shape']} is not mapped")
        mesh = bpy.data.meshes.new(obj.get("name", f"object{i}"))
        mesh.from_pydata(verts, [], faces)
        mesh.update()
        emission = as_rgb(obj["emission"]) if "emission" in obj else None
        if obj.get("two_sided_emission"):
            raise SystemExit("cycles_cornell.py: two-sided emission is not mapped")
        mesh.materials.append(diffuse_material(f"{obj.get('name', i)}-{obj['material']}",
                                               materials[obj["material"]], emission))
        ob = bpy.data.objects.new(mesh.name, mesh)
        scene.collection.objects.link(ob)

    # Clipping widened so that nothing in the box is clipped.
    add_camera(scene, desc["camera"], 1e-3, 1e7)
    black_world(scene)


def main():
    args = parse_args()
    with open(args.scene) as f:
        desc = json.load(f)
    clear_scene()
    build_scene(desc)
    c = configure(args, args.size, args.size)

    pixels = args.size * args.size
    for i in range(args.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        bpy.ops.render.render(write_still=False)
        seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
        print(json.dumps({
            "peer": "cycles", "version": bpy.app.version_string, "run": i, "threads": args.threads,
            "spp": args.spp, "size": args.size, "seconds": round(seconds, 4),
            "msamples_per_s": round(pixels * args.spp / seconds / 1e6, 4),
            "cpu_seconds": round(cpu, 4), "msamples_per_cpu_s": round(pixels * args.spp / cpu / 1e6, 4),
            "filter": c.pixel_filter_type, "filter_width": c.filter_width,
            "sampling_pattern": getattr(c, "sampling_pattern", "?"),
        }), flush=True)
    if args.out:
        img = bpy.data.images["Render Result"]
        img.save_render(os.path.abspath(args.out))
        print(json.dumps({"wrote": os.path.abspath(args.out)}), flush=True)
    if args.probe_light:
        # Render pixels are not readable from Render Result in background mode; reload the EXR.
        if not args.out:
            raise SystemExit("--probe-light needs --out")
        img = bpy.data.images.load(os.path.abspath(args.out))
        px = list(img.pixels)
        best = max(range(0, len(px), 4), key=lambda k: px[k] + px[k + 1] + px[k + 2])
        print(json.dumps({"brightest_pixel_rgb": px[best:best + 3]}), flush=True)


main()
