"""The peer for the path-traced built-in `materials` scene: Blender Cycles (Debian's blender 3.4).

Builds scenes/builtin/materials.json in an empty Blender scene, gives every sphere a Blender
Principled BSDF that approximates its Radiant material (a Mix of two for Radiant's `mix`, plus a
Translucent BSDF for the thin principled sheet), renders it with Cycles' path tracer on the CPU
and prints one JSON line per render:

  blender -b --factory-startup --python bench/peers/cycles_materials.py -- \
      --size 450x188 --spp 64 --threads 2 --repeat 3 --out /tmp/cycles_materials.exr

--list-materials prints the approximation chosen for each material as JSON lines and renders
nothing.

Scene, as Radiant reads it:
  * spheres: Radiant's "uv" tessellation (make_uv_sphere: N segments around y, N/2 rings, poles
    on +-y, 2N(rings - 1) triangles; 3968 at resolution 64), smooth-shaded with custom split
    normals = the exact sphere normals Radiant stores at the vertices.
  * floor: the 80 x 80 quad at y = 0 facing +y, Diffuse BSDF (roughness 0 = Lambert) with its
    albedo 0.35: an exact match, so it is not a Principled BSDF (it is not one of the materials).
  * point light: Blender POINT, radius 0, power = 4 pi I W. Checked: a 10 W/sr light (125.66 W)
    1 above a white Diffuse plane renders 0.79574 = (1/pi) 10 / 1^2 (expected 0.79577).
  * distant light: Blender SUN, angle 0, strength = the irradiance E (W/m^2), its -Z along the
    JSON's travel direction. Checked: strength 2 on a white plane it faces renders 0.63662 = 2/pi.
  * camera: pinhole at position looking at look_at with up, sensor fit VERTICAL, angle_y = fov
    (vertical, as Radiant's), clip 0.1 .. 100 as the JSON's near/far.
  * world: black (Radiant's path tracer has no sky here; render.ambient is the rasterizer's).
Integrator: path tracing, max bounces 64 of every kind (Radiant's default --max-depth, the scene
gives none), caustics on, no clamping, light threshold 0, no adaptive sampling, no denoiser,
Cycles' default sampling pattern (3.4: Progressive Multi-Jitter), Russian roulette as Cycles
does it (Radiant also uses RR). Pixel filter box of width 1 (Radiant --filter box) unless
--filter says otherwise. Linear 32-bit EXR, view transform Standard.

Timing, as cycles_cornell.py: wall seconds around bpy.ops.render.render() (Blender start-up,
the Python scene building and the EXR write excluded; Cycles' scene sync, shader compilation
and BVH build of the 71k triangles included). samples/s = width * height * spp / seconds.
"""

import argparse
import json
import math
import os
import sys
import time

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycles_common import add_camera, black_world, clear_scene, configure  # noqa: E402

# Radiant's conductor presets (docs/materials.md, material/conductor_ior.h): eta, k per channel
# and the preset roughness (GGX alpha).
CONDUCTORS = {
    "gold": ((0.1431, 0.3749, 1.4424), (3.9831, 2.3857, 1.6031), 0.2),
    "copper": ((0.2004, 0.9241, 1.1021), (3.9129, 2.4529, 2.1420), 0.15),
    "silver": ((0.1553, 0.1167, 0.1384), (4.8283, 3.1223, 2.1468), 0.06),
    "aluminium": ((1.6574, 0.8804, 0.5212), (9.2238, 6.2696, 4.8366), 0.2),
}
# Radiant's named presets (docs/materials.md, "Named presets") in JSON form.
PRESETS = {
    "mirror": {"type": "mirror", "reflectance": 0.9},
    "styrofoam": {"type": "lambert", "albedo": 0.9},
    "construction_paper": {"type": "oren_nayar", "albedo": [0.60, 0.10, 0.08], "sigma": 20},
    "plastic": {"type": "plastic", "albedo": [0.05, 0.15, 0.55], "roughness": 0.08, "ior": 1.5},
    "gold": {"type": "conductor", "preset": "gold"},
    "copper": {"type": "conductor", "preset": "copper"},
    "silver": {"type": "conductor", "preset": "silver"},
    "aluminium": {"type": "conductor", "preset": "aluminium"},
    "glass": {"type": "dielectric", "ior": 1.5},
}


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(prog="cycles_materials.py")
    p.add_argument("--scene", default=os.path.join(here, "..", "..", "scenes", "builtin", "materials.json"))
    p.add_argument("--spp", type=int, default=16)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--size", default="", help="WIDTHxHEIGHT (default: the scene's, 1200x500)")
    p.add_argument("--max-bounces", type=int, default=64)
    p.add_argument("--filter", choices=["box", "gaussian", "blackman-harris"], default="box")
    p.add_argument("--filter-width", type=float, default=None, help="pixels (box: 1)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--repeat", type=int, default=1, help="renders in this session (timed each)")
    p.add_argument("--out", default="", help="EXR to write (the last render)")
    p.add_argument("--list-materials", action="store_true", help="print the mapping and stop")
    return p.parse_args(argv)


def rgb(v):
    return (float(v),) * 3 if isinstance(v, (int, float)) else tuple(float(c) for c in v)



# --- Radiant material -> Principled parameters -------------------------------------------------
# Conventions: Radiant's "roughness" of conductor, dielectric, plastic, glossy and the pbrt coats
# is the GGX alpha itself; Blender's Principled "Roughness" is perceptual, alpha = roughness^2
# (Cycles 3.4), so Blender roughness = sqrt(alpha). Radiant's principled roughness is already
# perceptual (alpha = roughness^2, Mitsuba's definition), so it passes through unchanged.
# Principled "Specular" s gives F0 = 0.08 s: IOR 1.5 (F0 0.04) is specular 0.5.


def conductor_f0(eta, k, outside=1.0):
    """Normal-incidence reflectance of a metal of complex IOR eta + ik under a medium of IOR outside."""
    out = []
    for n, kk in zip(eta, k):
        n, kk = n / outside, kk / outside
        out.append(((n - 1) ** 2 + kk ** 2) / ((n + 1) ** 2 + kk ** 2))
    return tuple(out)


def specular_from_ior(ior):
    return ((ior - 1) / (ior + 1)) ** 2 / 0.08


def hapke_albedo(w, b0, h):
    """Directional albedo at normal incidence of Radiant's Hapke model (lunar.h), by quadrature."""
    gamma = math.sqrt(max(0.0, 1 - w))
    r0 = (1 - gamma) / (1 + gamma)

    def H(x):
        return 1 / (1 - w * x * (r0 + 0.5 * (1 - 2 * r0 * x) * math.log1p(1 / x)))

    n, total = 4000, 0.0
    for j in range(n):  # mu_i in (0, 1), midpoints; wo = normal, so the phase angle g = theta_i
        mu = (j + 0.5) / n
        tan_half_g = math.sqrt(max(0.0, (1 - mu) / (1 + mu)))
        surge = b0 / (1 + tan_half_g / h)
        f = (w / (4 * math.pi)) / (mu + 1) * ((1 + surge) + H(mu) * H(1.0) - 1)
        total += f * mu * 2 * math.pi / n
    return total


def approximate(name, m, materials):
    """A Radiant JSON material -> ("principled", params, note) or ("mix", fac, a, b, note) or
    ("thin", fac, params, base, note) or ("coat", ior, roughness, body, note). params are Principled
    inputs by name."""
    t = m.get("type", "lambert")
    if t == "preset":
        return approximate(name, PRESETS[m["name"]], materials)
    if t == "lambert":
        # Cycles' Principled diffuse is Burley's: Fd90 = 0.5 + 2 r cos_d^2; r = 0.5 makes Fd90
        # cross 1 at 45 deg half-angle, Burley's nearest to Lambert's constant (r 1 is retro-
        # reflective, r 0 dark at grazing).
        return ("principled", {"Base Color": rgb(m["albedo"]), "Roughness": 0.5, "Specular": 0.0},
                "Lambert -> Burley diffuse, roughness 0.5, specular 0")
    if t == "oren_nayar":
        # Oren-Nayar's retro-reflection grows with sigma; Burley's with roughness. Heuristic:
        # roughness = 0.5 (~Lambert) + sigma / 80 deg (sigma 20 -> 0.75, 40 -> 1).
        sigma = float(m.get("sigma", 20))
        return ("principled", {"Base Color": rgb(m["albedo"]), "Roughness": min(1.0, 0.5 + sigma / 80),
                               "Specular": 0.0},
                f"Oren-Nayar sigma {sigma:g} -> Burley diffuse, roughness {min(1.0, 0.5 + sigma / 80):g}, specular 0")
    if t == "lunar":
        # No lunar model in Cycles: Burley diffuse, roughness 1 (its retro-reflection stands in
        # for the opposition surge), base colour = Radiant's directional albedo at normal
        # incidence, computed here from the same formula.
        w = rgb(m.get("albedo", 0.9))
        if m.get("model") == "hapke":
            a = tuple(hapke_albedo(c, float(m.get("opposition_amplitude", 1.0)), float(m.get("opposition_width", 0.06)))
                      for c in w)
        else:
            a = tuple(c / 2 * (1 - math.log(2)) for c in w)
        return ("principled", {"Base Color": a, "Roughness": 1.0, "Specular": 0.0},
                "lunar -> Burley diffuse, roughness 1, base = Radiant's albedo at normal incidence "
                + "(%.3f, %.3f, %.3f)" % a)
    if t == "mirror":
        # Metallic 1, roughness 0: a delta mirror with Schlick F0 = the reflectance (Radiant's
        # mirror has no Fresnel: Cycles' rises to 1 at grazing).
        return ("principled", {"Base Color": rgb(m.get("reflectance", 0.9)), "Metallic": 1.0, "Roughness": 0.0},
                "mirror -> metallic 1, roughness 0, base = reflectance (Schlick towards white at grazing)")
    if t == "glossy":
        a = float(m.get("roughness", 0.1))
        return ("principled", {"Base Color": rgb(m.get("reflectance", 1)), "Metallic": 1.0, "Roughness": math.sqrt(a)},
                "glossy -> metallic 1, base = reflectance, roughness sqrt(alpha)")
    if t == "conductor":
        eta, k, preset_alpha = CONDUCTORS[m["preset"]] if "preset" in m else (rgb(m["eta"]), rgb(m["k"]), 0.0)
        au = float(m.get("roughness", preset_alpha))
        if m.get("distribution", "ggx") != "ggx":
            raise SystemExit(f"cycles_materials.py: {name}: only GGX conductors are mapped")
        coat = m.get("coating")
        if coat is None:
            p = {"Base Color": conductor_f0(eta, k), "Metallic": 1.0}
            note = "conductor -> metallic 1, base = F0 from (eta, k) (Schlick instead of the exact complex Fresnel)"
        else:
            # pbrt's coatedconductor: the metal's F0 under the coat's medium (IOR ci), dimmed by
            # the coat's transmission on the way out at normal incidence and the absorbing layer
            # (exp(-2 thickness)), under a real coat: a Mix Shader whose factor is a Fresnel node
            # of the coat's IOR, between the metal (weight 1 - F: the way in) and a GGX Glossy
            # BSDF of the coat's alpha (weight F), as Blender users layer a coat. Principled's
            # clear coat would reflect only 0.25 * Schlick(0.04) through a long-tailed GTR1 lobe,
            # a quarter of a real coat, and hide the coat's sharp reflections of the two delta
            # lights, which are most of Radiant's noise on this sphere.
            ci = float(coat.get("ior", 1.5))
            if coat.get("medium_albedo") is not None:
                raise SystemExit(f"cycles_materials.py: {name}: a scattering coat medium is not mapped")
            t_out = (1 - ((ci - 1) / (ci + 1)) ** 2) * math.exp(-2 * float(coat.get("thickness", 0.01)))
            f0 = tuple(c * t_out for c in conductor_f0(eta, k, ci))
            coat_r = math.sqrt(max(float(coat.get("roughness", 0)), 1e-6))
            p = {"Base Color": f0, "Metallic": 1.0}
            note = ("coated conductor -> Mix Shader (fac Fresnel(IOR %g)) of a metallic-1 Principled, base = "
                    "F0 under the coat x coat transmission x layer (%.3f, %.3f, %.3f), and a GGX Glossy "
                    "BSDF of roughness %.3f (sqrt(coat alpha))" % (ci, *f0, coat_r))
        if "roughness_v" in m:
            # Anisotropic GGX: Cycles has alpha_x = r^2/aspect along the tangent and r^2 aspect
            # across, aspect = sqrt(1 - 0.9 anisotropic). Radiant's alpha_u runs along dpdu (round
            # the sphere's y axis): the tangent comes from a Radial-Y Tangent node, and the
            # larger alpha is turned onto v by a rotation of 0.25 (90 deg) when alpha_v > alpha_u.
            av = float(m["roughness_v"])
            lo, hi = min(au, av), max(au, av)
            aspect = math.sqrt(lo / hi)
            p["Roughness"] = math.sqrt(math.sqrt(lo * hi))
            p["Anisotropic"] = min(1.0, (1 - aspect * aspect) / 0.9)
            p["Anisotropic Rotation"] = 0.25 if av > au else 0.0
            p["_tangent_radial_y"] = True
            note += f"; anisotropic {p['Anisotropic']:.3f}, roughness {p['Roughness']:.3f} (alpha {lo:g} x {hi:g})"
        else:
            p["Roughness"] = math.sqrt(au)
            note += f", roughness sqrt({au:g})"
        if coat is not None:
            return ("coat", ci, coat_r, ("principled", p, ""), note)
        return ("principled", p, note)
    if t == "dielectric":
        if m.get("thin"):
            raise SystemExit(f"cycles_materials.py: {name}: thin dielectric is not mapped")
        a = float(m.get("roughness", 0))
        ior = float(m.get("ior", 1.5))
        return ("principled", {"Base Color": (1.0, 1.0, 1.0), "Transmission": 1.0, "IOR": ior,
                               "Roughness": math.sqrt(a), "Transmission Roughness": 0.0},
                f"dielectric -> transmission 1, IOR {ior:g}, white, roughness sqrt({a:g})")
    if t == "plastic":
        model = m.get("model", "radiant")
        albedo = rgb(m.get("albedo", 0.5))
        a = float(m.get("roughness", 0))
        ior = float(m.get("ior", 1.5))
        if model == "pbrt":
            # pbrt's coateddiffuse has every bounce under the coat and a scattering layer: no
            # Principled lobe has that. Base colour = a crude normal-incidence estimate: the body
            # through the coat (T^2 = (1 - F0)^2) and the layer (exp(-d) down, exp(-2 d) back as
            # diffuse light), summed over internal reflections (mean diffuse internal reflectance
            # 0.6 at IOR 1.5, each round trip through the layer twice more), plus the layer's own
            # single scattering (1 - exp(-d)) a / 2 on the way out.
            d = float(m.get("thickness", 0.01))
            med = rgb(m.get("medium_albedo", 0))
            T2 = (1 - ((ior - 1) / (ior + 1)) ** 2) ** 2
            t1, t2 = math.exp(-d), math.exp(-2 * d)
            base = tuple(T2 * t1 * t2 * r / (1 - r * 0.6 * t2 * t2) + T2 * (1 - t1) * s * 0.5 * t2
                         for r, s in zip(albedo, med))
            return ("principled", {"Base Color": base, "Specular": specular_from_ior(ior), "Roughness": math.sqrt(a)},
                    "pbrt coated diffuse -> base (%.3f, %.3f, %.3f) estimated from body, layer and coat, "
                    "specular from IOR, roughness sqrt(coat alpha)" % base)
        # Radiant's and Mitsuba's plastic: a coloured body under a dielectric coat. Principled's
        # diffuse + dielectric specular of the same IOR; Cycles' diffuse is not dimmed by the
        # coat (Radiant's by (1 - F)^2, Mitsuba's by t^2 / eta^2 with internal reflections).
        # Mitsuba's Beckmann coat becomes GGX of the same alpha.
        dist = m.get("distribution", "ggx")
        return ("principled", {"Base Color": albedo, "Specular": specular_from_ior(ior), "Roughness": math.sqrt(a)},
                f"{model} plastic -> base = albedo, specular {specular_from_ior(ior):.2f} (IOR {ior:g}), "
                f"roughness sqrt({a:g})" + (" (Beckmann -> GGX)" if dist == "beckmann" else ""))
    if t == "principled":
        base = rgb(m.get("base_color", 0.5))
        r = float(m.get("roughness", 0.5))
        ior = float(m.get("ior", 1.5))
        if "specular" in m:
            spec = float(m["specular"])
            ior = 2 / (1 - math.sqrt(0.08 * spec)) - 1
        if m.get("thin"):
            # Mitsuba's principledthin: without spec_trans it reflects (1 - dt) Burley diffuse
            # and transmits dt base/pi, dt = diff_trans / 2. Blender 3.4's Principled has no
            # thin mode: Mix(fac dt) of Principled (diffuse only, specular 0) and Translucent.
            if float(m.get("spec_trans", 0)) > 0:
                raise SystemExit(f"cycles_materials.py: {name}: thin spec_trans is not mapped")
            dt = float(m.get("diff_trans", 0)) / 2
            return ("thin", dt, {"Base Color": base, "Roughness": r, "Specular": 0.0,
                                 "Sheen": float(m.get("sheen", 0)), "Sheen Tint": float(m.get("sheen_tint", 0))}, base,
                    f"principled thin -> Mix(fac {dt:g}) of Principled (diffuse, roughness {r:g}, specular 0) "
                    "and Translucent BSDF (base)")
        metallic, st = float(m.get("metallic", 0)), float(m.get("spec_trans", 0))
        # Radiant tints each refraction by sqrt(base) (base after entering and leaving); Cycles
        # tints each refraction by base: where only the transmission sees the base colour
        # (metallic 0, spec_trans 1) pass sqrt(base).
        sqrt_base = st >= 1 and metallic == 0
        p = {"Base Color": tuple(math.sqrt(c) for c in base) if sqrt_base else base,
             "Metallic": metallic, "Roughness": r, "Specular": specular_from_ior(ior), "IOR": ior,
             "Specular Tint": float(m.get("spec_tint", 0)), "Sheen": float(m.get("sheen", 0)),
             "Sheen Tint": float(m.get("sheen_tint", 0)), "Transmission": st, "Transmission Roughness": 0.0}
        note = "principled -> the same Disney parameters"
        if float(m.get("clearcoat", 0)) > 0:
            # Disney's clear coat GTR1 alpha = lerp(0.1, 0.001, gloss); Cycles' = roughness^2.
            alpha = 0.1 + (0.001 - 0.1) * float(m.get("clearcoat_gloss", 0))
            p["Clearcoat"] = float(m["clearcoat"])
            p["Clearcoat Roughness"] = math.sqrt(alpha)
            note += f"; clearcoat roughness {math.sqrt(alpha):.4f} = sqrt(lerp(0.1, 0.001, gloss))"
        if sqrt_base:
            note += "; base colour sqrt(base) (Cycles tints each refraction by it)"
        if float(m.get("anisotropic", 0)) or float(m.get("flatness", 0)):
            raise SystemExit(f"cycles_materials.py: {name}: principled anisotropic/flatness is not mapped")
        return ("principled", p, note)
    if t == "mix":
        a_name, b_name = m["materials"]
        w = float(m.get("weight", 0.5))
        return ("mix", w, approximate(a_name, materials[a_name], materials),
                approximate(b_name, materials[b_name], materials),
                f"mix -> Mix Shader (fac {w:g}) of the two parts' Principled BSDFs ({a_name}, {b_name})")
    raise SystemExit(f"cycles_materials.py: material {name}: type {t} is not mapped")


def build_shader(nt, desc):
    """Nodes for an approximate() result; returns the shader output socket."""
    kind = desc[0]
    if kind == "principled":
        params = desc[1]
        node = nt.nodes.new("ShaderNodeBsdfPrincipled")
        node.distribution = "GGX"  # single scattering, as Radiant's microfacets
        node.inputs["Specular"].default_value = 0.5
        node.inputs["Roughness"].default_value = 0.5
        for key, v in params.items():
            if key == "_tangent_radial_y":
                tangent = nt.nodes.new("ShaderNodeTangent")
                tangent.direction_type = "RADIAL"
                tangent.axis = "Y"
                nt.links.new(tangent.outputs["Tangent"], node.inputs["Tangent"])
                continue
            node.inputs[key].default_value = (*v, 1.0) if isinstance(v, tuple) else v
        return node.outputs["BSDF"]
    if kind == "thin":
        _, fac, params, base, _ = desc
        mix = nt.nodes.new("ShaderNodeMixShader")
        mix.inputs["Fac"].default_value = fac
        nt.links.new(build_shader(nt, ("principled", params, "")), mix.inputs[1])
        translucent = nt.nodes.new("ShaderNodeBsdfTranslucent")
        translucent.inputs["Color"].default_value = (*base, 1.0)
        nt.links.new(translucent.outputs["BSDF"], mix.inputs[2])
        return mix.outputs["Shader"]
    if kind == "coat":
        _, ior, roughness, body, _ = desc
        mix = nt.nodes.new("ShaderNodeMixShader")
        fresnel = nt.nodes.new("ShaderNodeFresnel")
        fresnel.inputs["IOR"].default_value = ior
        nt.links.new(fresnel.outputs["Fac"], mix.inputs["Fac"])
        nt.links.new(build_shader(nt, body), mix.inputs[1])
        glossy = nt.nodes.new("ShaderNodeBsdfGlossy")
        glossy.distribution = "GGX"
        glossy.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
        glossy.inputs["Roughness"].default_value = roughness
        nt.links.new(glossy.outputs["BSDF"], mix.inputs[2])
        return mix.outputs["Shader"]
    if kind == "mix":
        _, fac, a, b, _ = desc
        mix = nt.nodes.new("ShaderNodeMixShader")
        mix.inputs["Fac"].default_value = fac  # 0: all of the first, as Radiant's weight
        nt.links.new(build_shader(nt, a), mix.inputs[1])
        nt.links.new(build_shader(nt, b), mix.inputs[2])
        return mix.outputs["Shader"]
    raise AssertionError(kind)


def new_material(name, builder):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    for n in list(nt.nodes):
        nt.nodes.remove(n)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    out.target = "CYCLES"
    nt.links.new(builder(nt), out.inputs["Surface"])
    return mat


def lambert_diffuse(albedo):
    def builder(nt):
        d = nt.nodes.new("ShaderNodeBsdfDiffuse")
        d.inputs["Color"].default_value = (*albedo, 1.0)
        d.inputs["Roughness"].default_value = 0.0
        return d.outputs["BSDF"]
    return builder


def uv_sphere(center, radius, segments):
    """Radiant's make_uv_sphere without its seam and pole duplicates (same triangles)."""
    rings = max(2, segments // 2)
    dirs = [(0.0, 1.0, 0.0)]
    for i in range(1, rings):
        th = math.pi * i / rings
        for j in range(segments):
            ph = 2 * math.pi * j / segments
            dirs.append((math.sin(th) * math.cos(ph), math.cos(th), -math.sin(th) * math.sin(ph)))
    dirs.append((0.0, -1.0, 0.0))
    south = len(dirs) - 1

    def idx(i, j):  # ring i in 1..rings-1
        return 1 + (i - 1) * segments + (j % segments)

    faces = []
    for j in range(segments):
        faces.append((0, idx(1, j), idx(1, j + 1)))
        faces.append((idx(rings - 1, j), south, idx(rings - 1, j + 1)))
    for i in range(1, rings - 1):
        for j in range(segments):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            faces += [(a, b, c), (a, c, d)]
    verts = [tuple(center[k] + radius * dd[k] for k in range(3)) for dd in dirs]
    return verts, faces, dirs


def quad_rect(center, size, normal):
    """Radiant's rectangle quad; only the floor (normal +y) is needed here."""
    w, h = (size, size) if isinstance(size, (int, float)) else size
    if [float(c) for c in normal] != [0.0, 1.0, 0.0]:
        raise SystemExit("cycles_materials.py: only a +y quad is mapped")
    cx, cy, cz = center
    # The xy square facing +z turned onto +y: width along x, height along z, CCW from above.
    return [(cx - w / 2, cy, cz + h / 2), (cx + w / 2, cy, cz + h / 2),
            (cx + w / 2, cy, cz - h / 2), (cx - w / 2, cy, cz - h / 2)], [(0, 1, 2), (0, 2, 3)]


def build_scene(desc):
    scene = bpy.context.scene
    mats = desc["materials"]
    cache = {}
    for obj in desc["objects"]:
        name = obj["name"]
        if obj["shape"] == "sphere":
            if obj.get("kind", "uv") != "uv":
                raise SystemExit("cycles_materials.py: only uv spheres are mapped")
            verts, faces, normals = uv_sphere(obj.get("center", (0, 0, 0)), float(obj.get("radius", 1)),
                                              int(obj.get("resolution", 32)))
        elif obj["shape"] == "quad":
            verts, faces = quad_rect(obj.get("center", (0, 0, 0)), obj.get("size", 1), obj.get("normal", (0, 0, 1)))
            normals = None
        else:
            raise SystemExit(f"cycles_materials.py: shape {obj['shape']} is not mapped")
        mesh = bpy.data.meshes.new(name)
        mesh.from_pydata(verts, [], faces)
        mesh.update()
        if normals is not None:
            for poly in mesh.polygons:
                poly.use_smooth = True
            mesh.use_auto_smooth = True
            mesh.normals_split_custom_set_from_vertices(normals)
        mname = obj["material"]
        if mname not in cache:
            if obj["shape"] != "sphere" and mats[mname].get("type", "lambert") == "lambert":
                cache[mname] = new_material(mname, lambert_diffuse(rgb(mats[mname]["albedo"])))
            else:
                a = approximate(mname, mats[mname], mats)
                cache[mname] = new_material(mname, lambda nt, a=a: build_shader(nt, a))
        mesh.materials.append(cache[mname])
        ob = bpy.data.objects.new(name, mesh)
        scene.collection.objects.link(ob)

    for i, l in enumerate(desc.get("lights", [])):
        if l["type"] == "point":
            light = bpy.data.lights.new(f"light{i}", "POINT")
            light.energy = 4 * math.pi * float(l["intensity"])  # W; intensity I = P / (4 pi) W/sr
            light.shadow_soft_size = 0.0
            ob = bpy.data.objects.new(light.name, light)
            ob.location = Vector(l["position"])
        elif l["type"] == "distant":
            light = bpy.data.lights.new(f"light{i}", "SUN")
            light.energy = float(l["irradiance"])  # W/m^2 on a surface facing it
            light.angle = 0.0
            ob = bpy.data.objects.new(light.name, light)
            ob.rotation_euler = Vector(l["direction"]).normalized().to_track_quat("-Z", "Y").to_euler()
        else:
            raise SystemExit(f"cycles_materials.py: light {l['type']} is not mapped")
        if "color" in l:
            light.color = rgb(l["color"])
        scene.collection.objects.link(ob)

    cam_desc = desc["camera"]
    add_camera(scene, cam_desc, float(cam_desc.get("near", 1e-3)), float(cam_desc.get("far", 1e7)))
    black_world(scene)


def main():
    args = parse_args()
    with open(args.scene) as f:
        desc = json.load(f)
    if args.list_materials:
        on_spheres = {o["material"] for o in desc["objects"] if o["shape"] == "sphere"}
        for name, m in desc["materials"].items():
            if name not in on_spheres and m.get("type", "lambert") == "lambert":
                print(json.dumps({"material": name, "approximation": "Lambert (not on a sphere) -> "
                                  "Diffuse BSDF, roughness 0: exact"}), flush=True)
                continue
            a = approximate(name, m, desc["materials"])
            print(json.dumps({"material": name, "approximation": a[-1],
                              "inputs": a[1] if a[0] == "principled" else None}), flush=True)
        return
    if args.size:
        width, height = (int(v) for v in args.size.lower().split("x"))
    else:
        width, height = int(desc["render"]["width"]), int(desc["render"]["height"])
    clear_scene()
    build_scene(desc)
    c = configure(args, width, height)

    pixels = width * height
    for i in range(args.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        bpy.ops.render.render(write_still=False)
        seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
        print(json.dumps({
            "peer": "cycles", "scene": "materials", "version": bpy.app.version_string, "run": i,
            "threads": args.threads, "spp": args.spp, "size": f"{width}x{height}", "seed": args.seed,
            "seconds": round(seconds, 4), "msamples_per_s": round(pixels * args.spp / seconds / 1e6, 4),
            "cpu_seconds": round(cpu, 4), "msamples_per_cpu_s": round(pixels * args.spp / cpu / 1e6, 4),
            "filter": c.pixel_filter_type, "filter_width": c.filter_width,
            "sampling_pattern": getattr(c, "sampling_pattern", "?"),
        }), flush=True)
    if args.out:
        bpy.data.images["Render Result"].save_render(os.path.abspath(args.out))
        print(json.dumps({"wrote": os.path.abspath(args.out)}), flush=True)


main()
