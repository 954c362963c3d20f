#!/usr/bin/env python3
"""What a viewer should find in a file gdl2gltf wrote, read from the file itself.

  expected_counts.py FILE.(glb|gltf|obj) [--triangles N]

Prints one JSON object (standard library only):
  glTF: nodes, meshes (distinct meshes instanced by the scene's nodes), primitives
        (instanced draw calls; also split into triangle_primitives and
        line_primitives), triangles and line
        segments (instanced, mode 4/5/6 and 1/2/3), materials, textures, images,
        and "tree": [node name, parent node name or null] for every node.
  OBJ:  objects ('o' lines), triangles (each face of n corners is n-2),
        line segments, materials (newmtl in the mtllib files), images (distinct
        map_* files).
--triangles N is the count gdlinfo reports for the source model; if the file
holds a different number, the converter lost or invented triangles: exit 1.
"""
import json
import os
import struct
import sys


def read_gltf(path):
    data = open(path, "rb").read()
    if path.endswith(".glb"):
        magic, version, _length = struct.unpack_from("<4sII", data, 0)
        if magic != b"glTF" or version != 2:
            raise SystemExit(f"{path}: not a glTF 2.0 binary")
        clen, ctype = struct.unpack_from("<II", data, 12)
        if ctype != 0x4E4F534A:
            raise SystemExit(f"{path}: first chunk is not JSON")
        return json.loads(data[20:20 + clen])
    return json.loads(data)


def gltf_counts(path):
    j = read_gltf(path)
    nodes = j.get("nodes", [])
    parent = {}
    for i, n in enumerate(nodes):
        for c in n.get("children", []):
            parent[c] = i
    scene = j.get("scenes", [{}])[j.get("scene", 0)]
    # Walk the scene's trees: instanced counts.
    tris = lines = prims = tri_prims = line_prims = 0
    meshes = set()
    stack = list(scene.get("nodes", []))
    seen = 0
    while stack:
        i = stack.pop()
        seen += 1
        n = nodes[i]
        stack.extend(n.get("children", []))
        if "mesh" not in n:
            continue
        meshes.add(n["mesh"])
        for p in j["meshes"][n["mesh"]]["primitives"]:
            mode = p.get("mode", 4)
            if "indices" in p:
                count = j["accessors"][p["indices"]]["count"]
            else:
                count = j["accessors"][p["attributes"]["POSITION"]]["count"]
            prims += 1
            if mode in (4, 5, 6):
                tri_prims += 1
            elif mode in (1, 2, 3):
                line_prims += 1
            if mode == 4:
                tris += count // 3
            elif mode in (5, 6):
                tris += max(count - 2, 0)
            elif mode == 1:
                lines += count // 2
            elif mode == 3:
                lines += max(count - 1, 0)
            elif mode == 2:
                lines += count
    return {
        "file": os.path.basename(path),
        "kind": "gltf",
        "nodes": len(nodes),
        "scene_nodes": seen,
        "meshes": len(meshes),
        "primitives": prims,
        "triangle_primitives": tri_prims,
        "line_primitives": line_prims,
        "triangles": tris,
        "lines": lines,
        "materials": len(j.get("materials", [])),
        "textures": len(j.get("textures", [])),
        "images": len(j.get("images", [])),
        "tree": [[n.get("name"), nodes[parent[i]].get("name") if i in parent else None]
                 for i, n in enumerate(nodes)],
    }


def obj_counts(path):
    objects = tris = lines = 0
    mtllibs = []
    for line in open(path, encoding="utf-8", errors="replace"):
        w = line.split()
        if not w:
            continue
        if w[0] == "o":
            objects += 1
        elif w[0] == "f":
            tris += max(len(w) - 3, 0)
        elif w[0] == "l":
            lines += max(len(w) - 2, 0)
        elif w[0] == "mtllib":
            mtllibs.extend(w[1:])
    materials = 0
    images = set()
    for lib in mtllibs:
        for line in open(os.path.join(os.path.dirname(path), lib), encoding="utf-8"):
            w = line.split()
            if not w:
                continue
            if w[0] == "newmtl":
                materials += 1
            elif w[0].startswith("map_") or w[0] in ("bump", "disp", "decal"):
                images.add(w[-1])
    return {"file": os.path.basename(path), "kind": "obj", "objects": objects,
            "triangles": tris, "lines": lines, "materials": materials,
            "images": len(images)}


def main():
    args = sys.argv[1:]
    want_tris = None
    if "--triangles" in args:
        k = args.index("--triangles")
        want_tris = int(args[k + 1])
        del args[k:k + 2]
    if len(args) != 1:
        raise SystemExit(__doc__)
    path = args[0]
    counts = obj_counts(path) if path.endswith(".obj") else gltf_counts(path)
    if want_tris is not None:
        counts["gdlinfo_triangles"] = want_tris
    print(json.dumps(counts))
    if want_tris is not None and counts["triangles"] != want_tris:
        print(f"{path}: the file holds {counts['triangles']} triangles, gdlinfo "
              f"counts {want_tris} in the source", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
