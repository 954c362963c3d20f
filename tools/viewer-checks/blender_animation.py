"""Imports a recorded walk into Blender and checks how it plays.

  blender -b --factory-startup -t 1 --python-exit-code 3 \\
      --python tools/viewer-checks/blender_animation.py -- WALK.glb POSE.json [TOL_DEG TOL_CM]

POSE.json is what tools/viewer-checks/expected_pose.py printed. Blender's glTF
importer makes one action per animated node ("walk_leg1.hip", ...) with keys
at frame = time x the scene's frame rate (24 with factory settings), and
turns glTF's Y-up axes into its Z-up ones: a location (x, y, z) becomes
(x, -z, y) and a quaternion (x, y, z, w) becomes (w, x, -z, y). Checks:
- every action's frame range is 0 .. duration x fps (the walk's length);
- at frame POSE.time x fps, the joint's rotation_quaternion is the posture
  file's within TOL_DEG (default 0.2) and the body's location within TOL_CM
  (default 0.1).
Prints a final line "RESULT {json}"; exits 1 on a mismatch, 2 if the import
failed. numpy.bool is set back before bpy is imported (see blender_import.py).
"""
import json
import math
import sys

import numpy

if not hasattr(numpy, "bool") or numpy.bool is not bool:
    numpy.bool = bool

import bpy  # noqa: E402
from mathutils import Quaternion, Vector  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) not in (2, 4):
    print(__doc__)
    sys.exit(2)
path, pose_path = argv[:2]
tol_deg, tol_cm = (float(argv[2]), float(argv[3])) if len(argv) == 4 else (0.2, 0.1)
pose = json.load(open(pose_path))

bpy.ops.wm.read_factory_settings(use_empty=True)
try:
    bpy.ops.import_scene.gltf(filepath=path)
except Exception as e:  # noqa: BLE001 - any importer failure fails the check
    print(f"blender: import of {path} failed: {e}")
    sys.exit(2)

scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
errors = []
actions = [a for a in bpy.data.actions]
want_end = pose["duration"] * fps
ranges = {a.name: tuple(a.frame_range) for a in actions}
bad_ranges = {n: r for n, r in ranges.items() if abs(r[0]) > 1e-3 or abs(r[1] - want_end) > 1e-2}
if not actions:
    errors.append("no actions imported")
if bad_ranges:
    errors.append(f"{len(bad_ranges)} actions do not span 0..{want_end}: {sorted(bad_ranges.items())[:3]}")

joint = bpy.data.objects.get(pose["joint"])
body = bpy.data.objects.get("body")
if joint is None or body is None:
    print(f"blender: no object '{pose['joint']}' or 'body'")
    sys.exit(1)
frame = pose["time"] * fps
scene.frame_set(int(math.floor(frame)), subframe=frame - math.floor(frame))
x, y, z, w = pose["joint_rotation"]
want_q = Quaternion((w, x, -z, y))
got_q = joint.rotation_quaternion.normalized()
joint_error = math.degrees(got_q.rotation_difference(want_q).angle)
joint_error = min(joint_error, 360 - joint_error)
tx, ty, tz = pose["body_translation"]
body_error = (body.location - Vector((tx, -tz, ty))).length

got = {
    "fps": fps,
    "actions": len(actions),
    "frame_range": list(ranges.get("walk_" + pose["joint"], (None, None))),
    "frame": frame,
    "joint": pose["joint"],
    "joint_quaternion_wxyz": list(got_q),
    "joint_error_deg": joint_error,
    "body_location": list(body.location),
    "body_error_cm": body_error,
}
print(f"blender: {len(actions)} actions at {fps:g} fps, '{pose['joint']}' frames {got['frame_range']}")
print(f"blender: frame {frame:g} ({pose['time']} s): '{pose['joint']}' off by {joint_error:.4f} deg, "
      f"body at ({', '.join(f'{v:.3f}' for v in body.location)}) off by {body_error:.4f} cm")
if not joint_error <= tol_deg:
    errors.append(f"joint {pose['joint']} off by {joint_error} deg (tolerance {tol_deg})")
if not body_error <= tol_cm:
    errors.append(f"body off by {body_error} cm (tolerance {tol_cm})")
for e in errors:
    print(f"blender: MISMATCH {path}: {e}")
print("RESULT " + json.dumps(got))
sys.exit(1 if errors else 0)
