"""What the two Cycles peers (cycles_cornell.py, cycles_materials.py) set up alike: an empty
scene, Radiant's pinhole camera, a black world, and the Cycles integrator and film settings
their docstrings describe (path tracing on the CPU, every bounce limit the same, caustics on,
no clamping, no light threshold, no adaptive sampling, no denoiser, linear 32-bit EXR).
Imported from the scripts' own folder (Blender runs them with --python, not as a package)."""

import math

import bpy
from mathutils import Matrix, Vector


def clear_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.materials, bpy.data.cameras, bpy.data.lights):
        for block in list(coll):
            coll.remove(block)


def add_camera(scene, cam_desc, clip_start, clip_end):
    """The JSON camera (position, look_at, up, vertical fov in degrees) as the scene's camera."""
    cam = bpy.data.cameras.new("camera")
    cam.type = "PERSP"
    cam.sensor_fit = "VERTICAL"
    cam.angle_y = math.radians(cam_desc["fov"])
    cam.clip_start = clip_start
    cam.clip_end = clip_end
    cam_ob = bpy.data.objects.new("camera", cam)
    scene.collection.objects.link(cam_ob)
    pos = Vector(cam_desc["position"])
    forward = (Vector(cam_desc["look_at"]) - pos).normalized()
    right = forward.cross(Vector(cam_desc["up"])).normalized()
    up = right.cross(forward)
    # Blender's camera looks down its local -Z with +Y up and +X to the image's right.
    cam_ob.matrix_world = Matrix.Translation(pos) @ Matrix((right, up, -forward)).transposed().to_4x4()
    scene.camera = cam_ob


def black_world(scene):
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    bg = world.node_tree.nodes.get("Background")
    bg.inputs["Color"].default_value = (0, 0, 0, 1)
    bg.inputs["Strength"].default_value = 0.0
    scene.world = world


def configure(args, width, height):
    """Render and Cycles settings from args (threads, spp, max_bounces, seed, filter,
    filter_width); returns scene.cycles."""
    scene = bpy.context.scene
    r = scene.render
    r.engine = "CYCLES"
    r.resolution_x, r.resolution_y = width, height
    r.resolution_percentage = 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1
    r.threads_mode = "FIXED"
    r.threads = args.threads
    r.use_persistent_data = False
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.exr_codec = "ZIP"
    vs = scene.view_settings
    vs.view_transform = "Standard"
    vs.look = "None"
    vs.exposure = 0.0
    vs.gamma = 1.0
    c = scene.cycles
    c.device = "CPU"
    c.samples = args.spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.max_bounces = args.max_bounces
    c.diffuse_bounces = args.max_bounces
    c.glossy_bounces = args.max_bounces
    c.transmission_bounces = args.max_bounces
    c.transparent_max_bounces = args.max_bounces
    c.volume_bounces = 0
    c.caustics_reflective = True
    c.caustics_refractive = True
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.blur_glossy = 0.0
    c.seed = args.seed
    c.use_animated_seed = False
    c.film_exposure = 1.0
    c.film_transparent = False
    if hasattr(c, "use_light_tree"):
        c.use_light_tree = False
    if hasattr(c, "use_fast_gi"):
        c.use_fast_gi = False
    c.pixel_filter_type = {"box": "BOX", "gaussian": "GAUSSIAN", "blackman-harris": "BLACKMAN_HARRIS"}[args.filter]
    c.filter_width = args.filter_width if args.filter_width is not None else (1.0 if args.filter == "box" else 1.5)
    for layer in scene.view_layers:
        if hasattr(layer.cycles, "use_denoising"):
            layer.cycles.use_denoising = False
    return c
