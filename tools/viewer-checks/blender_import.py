"""Imports one gdl2gltf output file into an empty Blender scene and checks it.

  blender -b --factory-startup -t 1 --python-exit-code 3 \
      --python tools/viewer-checks/blender_import.py -- FILE EXPECTED.json

EXPECTED.json is what tools/viewer-checks/expected_counts.py printed for FILE.
Prints the counts Blender ends up with (objects, meshes, triangles = sum of
loop_triangles over mesh objects, loose edges, materials, images) and a final
line "RESULT {json}"; exits 1 if they disagree with EXPECTED.json or if an image
did not load, 2 if the import itself failed. For glTF it also checks the node
tree: every node whose name is unique in the file must be a Blender object of
that name whose parent is the node's parent (Blender keeps glTF node names and
makes duplicates unique with .001, .002, ...; a glTF node becomes an empty or a
mesh object, no armature, since the files have no skins).

Blender 3.4's glTF importer still uses numpy.bool, removed in numpy 1.24:
the alias is set back before bpy is imported.
"""
import json
import re
import sys

import numpy

if not hasattr(numpy, "bool") or numpy.bool is not bool:
    numpy.bool = bool

import bpy  # noqa: E402

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) != 2:
    print(__doc__)
    sys.exit(2)
path, expected_path = argv
expected = json.load(open(expected_path))

bpy.ops.wm.read_factory_settings(use_empty=True)
for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.materials, bpy.data.images):
    for item in list(coll):
        coll.remove(item)

try:
    if path.endswith(".obj"):
        result = bpy.ops.wm.obj_import(filepath=path)
    else:
        result = bpy.ops.import_scene.gltf(filepath=path)
except Exception as e:  # the operators raise RuntimeError on a failed import
    print(f"blender: importing {path} failed: {e}")
    sys.exit(2)
if "FINISHED" not in result:
    print(f"blender: importing {path} returned {result}")
    sys.exit(2)

tris = loose_edges = 0
for o in bpy.data.objects:
    if o.type == "MESH":
        m = o.data
        m.calc_loop_triangles()
        tris += len(m.loop_triangles)
        loose_edges += sum(1 for e in m.edges if e.is_loose)
bad_images = [i.name for i in bpy.data.images if i.size[0] == 0 or i.size[1] == 0]
got = {
    "objects": len(bpy.data.objects),
    "meshes": len(bpy.data.meshes),
    "triangles": tris,
    "loose_edges": loose_edges,
    "materials": len(bpy.data.materials),
    "images": len(bpy.data.images),
}
print("blender: " + " ".join(f"{k}={v}" for k, v in got.items()))

errors = []
if expected["kind"] == "gltf":
    want = {"objects": expected["nodes"], "meshes": expected["meshes"],
            "triangles": expected["triangles"], "materials": expected["materials"],
            "images": expected["images"]}
else:
    want = {"objects": expected["objects"], "meshes": expected["objects"],
            "triangles": expected["triangles"], "materials": expected["materials"],
            "images": expected["images"]}
if expected.get("lines"):
    # Line primitives become loose edges; Blender merges an edge given twice.
    want["loose_edges"] = expected["lines"]
for k, v in want.items():
    if got[k] != v:
        errors.append(f"{k}: Blender has {got[k]}, the file has {v}")
if bad_images:
    errors.append(f"images that did not load: {bad_images}")

tree_checked = 0
if expected["kind"] == "gltf":
    names = [n for n, _ in expected["tree"]]
    counts = {}
    for n in names:
        counts[n] = counts.get(n, 0) + 1
    base = lambda s: re.sub(r"\.\d{3}$", "", s)  # noqa: E731
    for name, parent in expected["tree"]:
        if name is None or counts[name] != 1:
            continue
        o = bpy.data.objects.get(name)
        if o is None:
            errors.append(f"node {name!r}: no Blender object of that name")
            continue
        got_parent = o.parent.name if o.parent else None
        if parent is not None and counts.get(parent, 0) != 1 and got_parent:
            got_parent = base(got_parent)
        if got_parent != parent:
            errors.append(f"node {name!r}: parent is {got_parent!r}, should be {parent!r}")
        tree_checked += 1
    for probe in ("leg1.knee", "leg1.foot"):
        o = bpy.data.objects.get(probe)
        if o is not None:
            print(f"blender: object {probe!r} ({o.type}) parent {o.parent.name if o.parent else None!r}")
    arm = [o.name for o in bpy.data.objects if o.type == "ARMATURE"]
    if arm:
        errors.append(f"unexpected armatures: {arm}")
    print(f"blender: node tree: parents checked for {tree_checked} uniquely named nodes")
got["tree_checked"] = tree_checked

for e in errors:
    print(f"blender: MISMATCH {path}: {e}")
print("RESULT " + json.dumps(got))
sys.stdout.flush()
sys.exit(1 if errors else 0)
