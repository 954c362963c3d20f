"""parts: 20,000 small polygons switching among 10 materials every 50 (a part
list, not a terrain), as NPSGDL2 and as OBJ/MTL, converted to .glb by
gdl2gltf (merged and in the 1994 order), assimp export and obj2gltf: time,
memory, how many primitives each output holds, and the validator's counts."""
import os
import sys

from . import gltf
from .context import f, fr, table
from .measure import WALL_S, as_json, ratio, warm_cache


def run(b):
    polygons = b.pick(20000, 20000, 500)
    gdl, obj = b.path("parts.gdl"), b.path("parts.obj")
    b.helper([sys.executable, os.path.join(b.repo, "tools", "modelgen", "make_parts.py"), "--gdl", gdl, "--obj", obj,
              "--polygons", polygons, "--materials", 10, "--run", 50], "generating the parts model")
    warm_cache([gdl, obj, b.path("parts.mtl")])
    g2g = b.bin["gdl2gltf"]
    cmds = [("gdl2gltf", "**gdl2gltf**", gdl, lambda o: [g2g, "-q", gdl, "-o", o]),
            ("gdl2gltf_keep_order", "gdl2gltf --keep-order (1994 grouping)", gdl,
             lambda o: [g2g, "-q", "--keep-order", gdl, "-o", o]),
            ("assimp", "assimp export -fglb2", obj, lambda o: ["assimp", "export", obj, o, "-fglb2"]),
            ("obj2gltf", "obj2gltf", obj, lambda o: [b.obj2gltf, "-i", obj, "-o", o])]
    runs = b.runs(5, 3)
    b.log("== parts: %d rounds, %d polygons, 10 materials, a change every 50" % (runs, polygons))
    outs = {k: b.path("parts_%s.glb" % k) for k, *_ in cmds}
    for _ in range(runs):
        for key, label, inp, argv in cmds:
            b.rec.measure("parts." + key, label, argv(outs[key]), output=outs[key], input=os.path.basename(inp),
                          input_bytes=os.path.getsize(inp), polygons=polygons)
    val = gltf.validate(b.repo, list(outs.values()))
    A = b.rec.series["parts.assimp"]
    rows = []
    for key, label, inp, _ in cmds:
        s = b.rec.series["parts." + key]
        c = gltf.contents(outs[key])
        vs = ratio(A.wall, s.wall, WALL_S)
        s.info.update(glb=c, validator=val[outs[key]], vs_assimp={"wall": as_json(vs)})
        rows.append([label, os.path.basename(inp), f(s.wall, 3), f(s.cpu, 3), "%.0f" % s.rss, f(c["bytes"] / 1e3, 0),
                     c["meshes"], c["primitives"], c["materials"], fr(vs), gltf.counts(val[outs[key]])])
        if key.startswith("gdl2gltf"):
            b.clean_glb.append(val[outs[key]])
    lines = ["%s polygons (quads: %s triangles), median of %d runs. Validator: errors / warnings / infos / hints; "
             "its codes: %s." % (format(polygons, ","), format(2 * polygons, ","), runs,
                                 "; ".join("%s: %s" % (k, ", ".join(val[o]["codes"]) or "none") for k, o in outs.items())),
             ""]
    lines += table(["converter", "input", "wall s", "cpu s", "peak RSS MiB", "output kB", "meshes", "primitives",
                    "materials", "assimp's wall ÷ this", "validator"], rows, right=range(2, 10))
    b.section("parts", "The parts model: many small polygons, many material changes", lines)
