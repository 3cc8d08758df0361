"""Imports an exported model.glb with Blender's own glTF importer and checks what a Blender user would get.

    blender -b --python bench/blender_import.py -- RUN/asset/model.glb [--render OUT.png] [--samples N] [--size PX]

Asserts, printing what it found: exactly one mesh object; its triangle count equals asset.json's `triangles` (the
asset.json beside the glb); one material whose Principled BSDF has an image texture upstream of Base Color, of
Metallic and of Roughness (the one metallicRoughness image), and of Normal through a Normal Map node in tangent space;
every such image has the asset's texture size. Exits 1 on the first failed check, 0 when all hold (the script runs
inside Blender, so failures exit through sys.exit rather than an uncaught exception, which Blender only prints).

With --render, the model is rendered by Cycles on the CPU under the asset's environment.hdr from a camera on the
asset's +Z side (the front the dataset's first cameras usually face), a few samples, to OUT.png.
Debian 12: apt-get install -y --no-install-recommends blender python3-numpy (Blender 3.4.1 with its glTF importer,
which needs NumPy; the package only recommends it).
"""

import json
import math
import os
import sys

import bpy
import numpy

# Debian 12's Blender 3.4.1 importer still calls numpy.bool, an alias NumPy 1.24 (Debian 12's python3-numpy,
# which the importer needs) removed; without it every import of a mesh stops with an AttributeError.
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def fail(message):
    print(f"FAIL: {message}", flush=True)
    sys.exit(1)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
    if not argv:
        fail("usage: blender -b --python bench/blender_import.py -- model.glb [--render OUT.png] [--samples N] [--size PX]")
    options = {"glb": argv[0], "render": None, "samples": 16, "size": 256}
    rest = argv[1:]
    for key, value in zip(rest[::2], rest[1::2]):
        name = key.lstrip("-")
        if name not in options or name == "glb":
            fail(f"unknown option {key}")
        options[name] = value if name == "render" else int(value)
    return options


def images_upstream(socket):
    """Every Image Texture node feeding `socket`, through any chain of nodes (Separate RGB, Normal Map, ...)."""
    found, stack, seen = [], [socket], set()
    while stack:
        s = stack.pop()
        for link in s.links:
            node = link.from_node
            if node.name in seen:
                continue
            seen.add(node.name)
            if node.type == "TEX_IMAGE":
                found.append(node)
            stack.extend(i for i in node.inputs if i.is_linked)
    return found


def main():
    options = parse_args()
    glb = os.path.abspath(options["glb"])
    asset_json = os.path.join(os.path.dirname(glb), "asset.json")
    if not os.path.exists(asset_json):
        fail(f"{asset_json} is missing: the check compares the triangle count with it")
    with open(asset_json) as f:
        asset = json.load(f)

    # An empty scene, so the default cube, camera and light do not count as imported objects.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=glb)
    if result != {"FINISHED"}:
        fail(f"the glTF importer returned {result}")

    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    print(f"objects: {[(o.name, o.type) for o in bpy.context.scene.objects]}")
    if len(meshes) != 1:
        fail(f"{len(meshes)} mesh objects, expected 1")
    mesh = meshes[0].data
    mesh.calc_loop_triangles()
    triangles = len(mesh.loop_triangles)
    print(f"mesh: {len(mesh.vertices)} vertices, {len(mesh.polygons)} faces, {triangles} triangles, "
          f"UV maps {[uv.name for uv in mesh.uv_layers]}; asset.json: {asset['triangles']} triangles, "
          f"{asset['vertices']} vertices")
    if triangles != asset["triangles"]:
        fail(f"{triangles} triangles in Blender, asset.json says {asset['triangles']}")
    if not mesh.uv_layers:
        fail("no UV map")

    materials = [m for m in mesh.materials if m is not None]
    if len(materials) != 1 or not materials[0].use_nodes:
        fail(f"expected one node material, found {[m.name for m in materials]}")
    material = materials[0]
    bsdfs = [n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"]
    if len(bsdfs) != 1:
        fail(f"{len(bsdfs)} Principled BSDF nodes in {material.name}, expected 1")
    bsdf = bsdfs[0]

    size = asset["texture_size"]
    checks = {"Base Color": None, "Metallic": None, "Roughness": None, "Normal": None}
    for socket_name in checks:
        images = images_upstream(bsdf.inputs[socket_name])
        names = [(n.image.name, tuple(n.image.size), n.image.colorspace_settings.name) for n in images if n.image]
        print(f"{socket_name}: {names if names else 'no image texture'}")
        if not names:
            fail(f"no image texture connected to the Principled BSDF's {socket_name}")
        for name, image_size, _ in names:
            if image_size != (size, size):
                fail(f"{name} is {image_size[0]}×{image_size[1]}, asset.json says {size}²")
        checks[socket_name] = names
    if checks["Metallic"][0][0] != checks["Roughness"][0][0]:
        fail("Metallic and Roughness come from different images; glTF packs them in one (B and G)")
    normal_maps = [l.from_node for l in bsdf.inputs["Normal"].links if l.from_node.type == "NORMAL_MAP"]
    if not normal_maps or normal_maps[0].space != "TANGENT":
        fail("the Normal input is not fed by a tangent-space Normal Map node")
    if checks["Base Color"][0][2] != "sRGB" or checks["Normal"][0][2] != "Non-Color":
        fail("colour spaces: base colour must be sRGB, the normal map Non-Color")
    # KHR_materials_specular: Blender 3.4 converts it into its Specular/Specular Tint inputs (often a baked
    # image); printed, not asserted, since how it converts differs between Blender versions.
    for socket_name in ("Specular", "Specular Tint"):
        socket = bsdf.inputs[socket_name]
        images = [n.image.name for n in images_upstream(socket) if n.image]
        print(f"{socket_name}: {images if images else f'value {socket.default_value:.3f}'}")

    if options["render"]:
        render(options, os.path.dirname(glb), meshes[0])
    print("OK: one mesh, triangle count as asset.json, base colour, metallic/roughness and normal map textures wired")


def render(options, folder, obj):
    scene = bpy.context.scene
    hdr = os.path.join(folder, "environment.hdr")
    world = bpy.data.worlds.new("environment")
    scene.world = world
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    if os.path.exists(hdr):
        texture = nodes.new("ShaderNodeTexEnvironment")
        texture.image = bpy.data.images.load(hdr)
        links.new(texture.outputs["Color"], nodes["Background"].inputs["Color"])
    # The asset is the normalised scene (the region of interest is the unit sphere); glTF's +Z is Blender's −Y.
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.data.lens_unit = "FOV"
    camera.data.angle = math.radians(40)
    camera.location = (0.0, -3.2, 1.0)
    direction = -camera.location.normalized()
    camera.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = options["samples"]
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = options["size"]
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    # Plain sRGB like the viewer and the tool's renders; Blender's default Filmic would flatten the highlights.
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = os.path.abspath(options["render"])
    bpy.ops.render.render(write_still=True)
    if not os.path.exists(scene.render.filepath):
        fail(f"the render did not write {scene.render.filepath}")
    print(f"render: {scene.render.filepath} ({options['size']}², {options['samples']} samples, Cycles CPU)")


try:
    main()
except SystemExit:
    raise
except Exception as error:  # an API change or a broken file: report it as a failure, not a Blender traceback
    import traceback

    traceback.print_exc()
    fail(f"{type(error).__name__}: {error}")
