"""convert: a 2M-triangle terrain to .glb by gdl2gltf (polygons and tmesh
forms), assimp export and obj2gltf, with and without vertex normals (issue 3,
"Speed"); obj: the same terrain to .obj by gdl2gltf and by assimp export."""
import os
import shutil

from . import gltf
from .context import f, mb, table
from .measure import ratio, warm_cache

CONVERTERS = [  # key, label, which input, argv (bin, input, output)
    ("gdl_poly", "**gdl2gltf** (polygons)", "poly", lambda b, i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o]),
    ("assimp", "assimp export -fglb2", "obj", lambda b, i, o: ["assimp", "export", i, o, "-fglb2"]),
    ("gdl_tmesh", "**gdl2gltf** (tmesh)", "tmesh", lambda b, i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o]),
    ("obj2gltf", "obj2gltf", "obj", lambda b, i, o: [b.obj2gltf, "-i", i, "-o", o]),
]


def inputs(b, n, normals):
    poly, obj = b.terrain(n, "polygons", normals, obj=True)
    tmesh, _ = b.terrain(n, "tmesh", normals)
    return {"poly": poly, "tmesh": tmesh, "obj": obj}


def run(b):
    n = b.pick(2000000, 500000, 2000)
    variants = ["plain", "normals"]
    ins = {v: inputs(b, n, v == "normals") for v in variants}
    n = b.triangles[ins["plain"]["poly"]]
    warm_cache([p for d in ins.values() for p in d.values()])
    runs = b.runs(5, 3)
    keep = b.path("validate")
    os.makedirs(keep, exist_ok=True)
    b.log("== convert: %d rounds, %s triangles, %s" % (runs, format(n, ","), " and ".join(variants)))
    for r in range(runs):
        # The order turns each round, so that each converter runs after each
        # other one as often: a process that starts just after one that freed
        # a gigabyte pays more for its fresh pages on a virtual machine whose
        # host takes freed memory back (bench/README.md, "Where the time goes").
        order = CONVERTERS[r % len(CONVERTERS):] + CONVERTERS[:r % len(CONVERTERS)]
        for v in variants:
            for key, label, which, argv in order:
                out = b.path("out.glb")
                b.rec.measure("convert.%s.%s" % (v, key), label, argv(b, ins[v][which], out), output=out,
                              variant=v, input=os.path.basename(ins[v][which]), input_bytes=os.path.getsize(ins[v][which]))
                if r == 0:  # the first run's output is validated after the rounds
                    shutil.move(out, os.path.join(keep, "%s_%s.glb" % (v, key)))
                else:
                    os.remove(out)
        S = lambda v, k: b.rec.series["convert.%s.%s" % (v, k)].runs[-1]["wall_s"]  # noqa: E731
        b.log("   round %d/%d: %s" % (r + 1, runs, "; ".join(
            "%s: gdl2gltf %.2f s, assimp %.2f s, obj2gltf %.2f s" % (v, S(v, "gdl_poly"), S(v, "assimp"), S(v, "obj2gltf"))
            for v in variants)))
    b.log("   validating the outputs (Khronos glTF-Validator)")
    files = [os.path.join(keep, "%s_%s.glb" % (v, k)) for v in variants for k, *_ in CONVERTERS]
    val = gltf.validate(b.repo, files)
    rows = []
    for v in variants:
        A = b.rec.series["convert.%s.assimp" % v]
        for key, label, which, _ in CONVERTERS:
            s = b.rec.series["convert.%s.%s" % (v, key)]
            vf = os.path.join(keep, "%s_%s.glb" % (v, key))
            s.info["validator"] = val[vf]
            s.info["glb"] = gltf.contents(vf)
            if key == "obj2gltf":
                label += " " + b.versions.get("obj2gltf", "")
            # /usr/bin/time counts CPU in 10 ms: a dry run's small conversion may show 0.
            rows.append([v, label, s.info["input"], f(mb(ins[v][which]), 1), f(s.wall), f(s.cpu), "%.0f" % s.rss,
                         f(s.runs[-1]["output_bytes"] / 1e6, 1), f(A.wall / s.wall), (f(A.cpu / s.cpu) if s.cpu > 0 else "n/a"), f(s.rss / A.rss),
                         gltf.counts(val[vf])])
    shutil.rmtree(keep, ignore_errors=True)
    lines = ["Median of %d runs, %s triangles, interleaved. Validator: errors / warnings / infos / hints."
             % (runs, format(n, ",")), ""]
    lines += table(["variant", "converter", "input", "input MB", "wall s", "cpu s", "peak RSS MiB", "output MB",
                    "assimp's wall ÷ this", "assimp's cpu ÷ this", "this RSS ÷ assimp's", "validator"], rows,
                   right=range(3, 11))
    lines += ["", "Runs (wall s): " + "; ".join(
        "%s %s %s" % (v, k, " ".join("%.2f" % x["wall_s"] for x in b.rec.series["convert.%s.%s" % (v, k)].runs))
        for v in variants for k, *_ in CONVERTERS)]
    b.section("convert", "Conversion to .glb", lines)
    for v in variants:
        A, O = (b.rec.series["convert.%s.%s" % (v, k)] for k in ("assimp", "obj2gltf"))
        for key, form in (("gdl_poly", "polygons"), ("gdl_tmesh", "tmesh")):
            g = b.rec.series["convert.%s.%s" % (v, key)]
            b.target("convert", "%s, %s: faster than assimp export (wall)" % (v, form), ratio(A.wall, g.wall), ">=", 4)
            b.target("convert", "%s, %s: peak memory ÷ assimp export's" % (v, form), ratio(g.rss, A.rss), "<=", 0.5)
            b.target("convert", "%s, %s: faster than obj2gltf (wall)" % (v, form), ratio(O.wall, g.wall), ">=", 8)
    b.clean_glb += [val[p] for p in files if "_gdl_" in os.path.basename(p)]


def run_obj(b):
    n = b.pick(2000000, 500000, 2000)
    ins = inputs(b, n, False)
    n = b.triangles[ins["poly"]]
    warm_cache(ins.values())
    runs = b.runs(5, 3)
    cmds = [("gdl_poly", "**gdl2gltf** (polygons)", "poly", lambda i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o]),
            ("assimp", "assimp export -fobj", "obj", lambda i, o: ["assimp", "export", i, o, "-fobj"]),
            ("gdl_tmesh", "**gdl2gltf** (tmesh)", "tmesh", lambda i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o])]
    b.log("== obj: %d rounds, %s triangles to .obj" % (runs, format(n, ",")))
    out = b.path("out.obj")
    for r in range(runs):
        for key, label, which, argv in cmds:
            b.rec.measure("obj." + key, label, argv(ins[which], out), output=out, input=os.path.basename(ins[which]))
            os.remove(out)
    A = b.rec.series["obj.assimp"]
    rows = [[label, b.rec.series["obj." + k].info["input"], f(b.rec.series["obj." + k].wall),
             f(b.rec.series["obj." + k].cpu), "%.0f" % b.rec.series["obj." + k].rss,
             f(b.rec.series["obj." + k].runs[-1]["output_bytes"] / 1e6, 1),
             f(A.wall / b.rec.series["obj." + k].wall), f(b.rec.series["obj." + k].rss / A.rss)]
            for k, label, *_ in cmds]
    lines = ["Median of %d runs, %s triangles (plain), interleaved. No target: shown beside the .glb figures."
             % (runs, format(n, ",")), ""]
    lines += table(["converter", "input", "wall s", "cpu s", "peak RSS MiB", "output MB", "assimp's wall ÷ this",
                    "this RSS ÷ assimp's"], rows)
    b.section("obj", "Conversion to .obj", lines)
