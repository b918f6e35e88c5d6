# Blender's Freestyle drawing the same mesh as inkview, for scripts/bench.py. Run as
#   blender -b --factory-startup -noaudio --python-exit-code 1 -P blender_freestyle.py -- MESH.obj SIZE OUT.png RUNS
# It imports the OBJ, frames it like inkview's default view, enables Freestyle lines (silhouette,
# border, crease) and renders RUNS times with and RUNS times without Freestyle, after a warm-up
# render. The difference of the medians is the time Freestyle spends on lines; printed as
#   freestyle_ms <with> plain_ms <without> triangles <n>
import math
import statistics
import sys
import time

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
mesh_path, size, out_path = args[0], int(args[1]), args[2]
runs = int(args[3]) if len(args) > 3 else 1

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.wm.obj_import(filepath=mesh_path)
objects = [o for o in scene.objects if o.type == "MESH"]
triangles = sum(sum(len(p.vertices) - 2 for p in o.data.polygons) for o in objects)

# Frame the bounding sphere as inkview does by default (40-degree vertical field of view).
corners = [o.matrix_world @ Vector(c) for o in objects for c in o.bound_box]
low = Vector((min(c.x for c in corners), min(c.y for c in corners), min(c.z for c in corners)))
high = Vector((max(c.x for c in corners), max(c.y for c in corners), max(c.z for c in corners)))
center = (low + high) / 2
radius = max((c - center).length for c in corners)
camera_data = bpy.data.cameras.new("camera")
camera_data.angle = math.radians(40)
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
distance = radius / math.sin(math.radians(20)) * 1.1
# OBJ import turns inkfin's Y-up into Blender's Z-up: look along -Y from the front.
camera.location = center + Vector((0, -distance, 0))
camera.rotation_euler = (math.radians(90), 0, 0)
scene.camera = camera
world = bpy.data.worlds.new("paper")
world.color = (1.0, 1.0, 1.0)  # white paper behind black lines
scene.world = world
light_data = bpy.data.lights.new("sun", "SUN")
light = bpy.data.objects.new("sun", light_data)
light.rotation_euler = (math.radians(45), 0, math.radians(30))
scene.collection.objects.link(light)

# The cheapest engine Freestyle runs with: Eevee needs a GL context, so Cycles on the CPU with one
# sample and no bounces stands for "the fill"; Freestyle's cost is measured as a difference.
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 1
scene.cycles.max_bounces = 0
scene.cycles.use_denoising = False
scene.render.resolution_x = size
scene.render.resolution_y = size
scene.render.resolution_percentage = 100
scene.render.filepath = out_path
scene.render.line_thickness_mode = "ABSOLUTE"
scene.render.line_thickness = 2.0
view_layer = scene.view_layers[0]
settings = view_layer.freestyle_settings
settings.crease_angle = math.radians(180 - 40)  # inkbake's default crease: 40 degrees of bend
lineset = settings.linesets[0] if settings.linesets else settings.linesets.new("lines")
if lineset.linestyle is None:
    lineset.linestyle = bpy.data.linestyles.new("ink")
lineset.linestyle.color = (0, 0, 0)
lineset.select_by_visibility = True
lineset.select_by_edge_types = True
lineset.select_silhouette = True
lineset.select_border = True
lineset.select_crease = True
for name in ("select_contour", "select_external_contour", "select_material_boundary",
             "select_suggestive_contour", "select_ridge_valley", "select_edge_mark"):
    setattr(lineset, name, False)


def render_ms(freestyle):
    scene.render.use_freestyle = freestyle
    view_layer.use_freestyle = freestyle
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    return (time.perf_counter() - start) * 1000.0


render_ms(False)  # warm-up: scene sync, kernel load
plain = statistics.median(render_ms(False) for _ in range(runs))
with_lines = statistics.median(render_ms(True) for _ in range(runs))
print("freestyle_ms %.1f plain_ms %.1f triangles %d" % (with_lines, plain, triangles), flush=True)
