"""Renders frames of a recorded walk with Blender (Workbench, textured).

  xvfb-run -a blender -b --factory-startup -t 1 --python-exit-code 3 \\
      --python tools/viewer-checks/blender_frames.py -- WALK.glb OUT_PREFIX TIME...

Imports WALK.glb, and for each TIME (seconds) sets the scene to that frame of
the imported animation and renders OUT_PREFIX_<i>.png (480 x 270) from one
camera, fixed for all frames: beside the body's path, aimed at its middle, so
that the frames show the robot moving. What docs/recording.md shows.
"""
import sys

import numpy

if not hasattr(numpy, "bool") or numpy.bool is not bool:
    numpy.bool = bool

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) < 3:
    print(__doc__)
    sys.exit(2)
path, prefix, times = argv[0], argv[1], [float(t) for t in argv[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
scene = bpy.context.scene
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "TEXTURE"
scene.render.resolution_x, scene.render.resolution_y = 480, 270
fps = scene.render.fps / scene.render.fps_base
body = bpy.data.objects["body"]
path_points = []
for t in times:
    scene.frame_set(int(round(t * fps)))
    path_points.append(body.matrix_world.translation.copy())
middle = sum(path_points, Vector()) / len(path_points)
camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(camera)
scene.camera = camera
target = Vector((middle.x, middle.y, 75))  # Blender's Z is up; cm
camera.location = target + Vector((320, -820, 260))
camera.rotation_euler = (target - camera.location).to_track_quat("-Z", "Y").to_euler()
for i, t in enumerate(times):
    scene.frame_set(int(round(t * fps)))
    scene.render.filepath = f"{prefix}_{i}.png"
    bpy.ops.render.render(write_still=True)
    print(f"blender: frame {t} s -> {scene.render.filepath}")
