"""convert: a 2M-triangle terrain to .glb by gdl2gltf (polygons and tmesh
forms), assimp export and obj2gltf, with and without vertex normals (issue 3,
"Speed"), and as 1M quads with face normals, the 1990s terrain file's form,
plain and textured (a texgen'd sand, as the bundled terrain's), by gdl2gltf
and assimp export (issue 18); obj: the same terrain to .obj by gdl2gltf and
by assimp export."""
import os
import shutil

from . import gltf
from .context import f, fr, mb, table
from .measure import CPU_S, RSS_MIB, WALL_S, as_json, ratio, warm_cache

CONVERTERS = [  # key, label, which input, argv (bin, input, output)
    ("gdl_poly", "**gdl2gltf** (polygons)", "poly", lambda b, i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o]),
    ("assimp", "assimp export -fglb2", "obj", lambda b, i, o: ["assimp", "export", i, o, "-fglb2"]),
    ("gdl_tmesh", "**gdl2gltf** (tmesh)", "tmesh", lambda b, i, o: [b.bin["gdl2gltf"], "-q", i, "-o", o]),
    ("obj2gltf", "obj2gltf", "obj", lambda b, i, o: [b.obj2gltf, "-i", i, "-o", o]),
]


def POLYGON_TARGETS(cores):
    """The polygon form against assimp export (issue 18): wall time at least
    8x on 2 cores, 10x on 4 or more (more readers), at most 0.3x its peak memory."""
    return (10 if cores >= 4 else 8), 0.3


def MACHINE(m):
    """What a target's figure was measured on, kept beside it in the JSON."""
    return {"cores": m["cores"], "cpu_model": m["cpu_model"]}


def inputs(b, n, normals):
    poly, obj = b.terrain(n, "polygons", normals, obj=True)
    tmesh, _ = b.terrain(n, "tmesh", normals)
    return {"poly": poly, "tmesh": tmesh, "obj": obj}


# The variants: which input each converter reads. "quads": each grid cell a
# `polygon 4 normal` (not planar, as a heightfield's cells are not), and in
# the OBJ a quad face with its normal: two triangles each, flat shaded.
# "textured": those quads under the sand texture and a 1 m `texgen linear`,
# and in the OBJ the same coordinates as `vt`.
VARIANTS = ["plain", "normals", "quads", "textured"]
QUAD_VARIANTS = ("quads", "textured")


def converters(v):
    return [c for c in CONVERTERS if v not in QUAD_VARIANTS or c[0] in ("gdl_poly", "assimp")]


def library(b):
    """The definitions a textured terrain names: gdl2gltf's --library files."""
    d = os.path.join(b.repo, "models", "aquarobot")
    return ["--library", os.path.join(d, "materials.gdl"), "--library", os.path.join(d, "textures.gdl")]


def argv_for(b, v, key, argv, i, o):
    """A converter's command line for variant v: gdl2gltf's on a textured
    terrain loads the texture library first."""
    a = argv(b, i, o)
    return a[:1] + library(b) + a[1:] if v == "textured" and key.startswith("gdl_") else a


def variant_inputs(b, n, v):
    if v in QUAD_VARIANTS:
        quads, obj = b.terrain(n, "quads", obj=True, texture="sand" if v == "textured" else None)
        return {"poly": quads, "obj": obj}
    return inputs(b, n, v == "normals")


def run(b):
    n = b.pick(2000000, 500000, 2000)
    variants = VARIANTS
    ins = {v: variant_inputs(b, n, v) for v in variants}
    n = b.triangles[ins["plain"]["poly"]]
    warm_cache([p for d in ins.values() for p in d.values()])
    # Five rounds with --quick too: at 0.5M gdl2gltf runs 0.1 s on two
    # threads, and one round in which the second core is busy elsewhere
    # moves a median of three by a third (per-round ratios of 7.0 to 15.1
    # in three quick runs of 2026-12-21); assimp, on one thread, barely.
    runs = b.runs(5, 5)
    keep = b.path("validate")
    os.makedirs(keep, exist_ok=True)
    b.log("== convert: %d rounds, %s triangles, %s" % (runs, format(n, ","), " and ".join(variants)))
    for r in range(runs):
        # The order turns each round, so that each converter runs after each
        # other one as often: a process that starts just after one that freed
        # a gigabyte pays more for its fresh pages on a virtual machine whose
        # host takes freed memory back (bench/README.md, "Where the time goes").
        for v in variants:
            cs = converters(v)
            order = cs[r % len(cs):] + cs[:r % len(cs)]
            for key, label, which, argv in order:
                out = b.path("out.glb")
                b.rec.measure("convert.%s.%s" % (v, key), label, argv_for(b, v, key, argv, ins[v][which], out),
                              output=out,
                              variant=v, input=os.path.basename(ins[v][which]), input_bytes=os.path.getsize(ins[v][which]))
                if r == 0:  # the first run's output is validated after the rounds
                    shutil.move(out, os.path.join(keep, "%s_%s.glb" % (v, key)))
                else:
                    os.remove(out)
        S = lambda v, k: b.rec.series["convert.%s.%s" % (v, k)].runs[-1]["wall_s"]  # noqa: E731
        b.log("   round %d/%d: %s" % (r + 1, runs, "; ".join(
            "%s: %s" % (v, ", ".join("%s %.2f s" % (k, S(v, k)) for k, *_ in converters(v) if k != "gdl_tmesh"))
            for v in variants)))
    b.log("   validating the outputs (Khronos glTF-Validator)")
    files = [os.path.join(keep, "%s_%s.glb" % (v, k)) for v in variants for k, *_ in converters(v)]
    val = gltf.validate(b.repo, files)
    rows = []
    for v in variants:
        A = b.rec.series["convert.%s.assimp" % v]
        for key, label, which, _ in converters(v):
            s = b.rec.series["convert.%s.%s" % (v, key)]
            vf = os.path.join(keep, "%s_%s.glb" % (v, key))
            s.info["validator"] = val[vf]
            s.info["glb"] = gltf.contents(vf)
            if key == "obj2gltf":
                label += " " + b.versions.get("obj2gltf", "")
            vs = {"wall": ratio(A.wall, s.wall, WALL_S), "cpu": ratio(A.cpu, s.cpu, CPU_S),
                  "rss": ratio(s.rss, A.rss, RSS_MIB)}
            s.info["vs_assimp"] = {k: as_json(x) for k, x in vs.items()}
            rows.append([v, label, s.info["input"], f(mb(ins[v][which]), 1), f(s.wall), f(s.cpu), "%.0f" % s.rss,
                         f(s.runs[-1]["output_bytes"] / 1e6, 1), fr(vs["wall"]), fr(vs["cpu"]), fr(vs["rss"]),
                         gltf.counts(val[vf])])
    shutil.rmtree(keep, ignore_errors=True)
    lines = ["Median of %d runs, %s triangles, interleaved. Validator: errors / warnings / infos / hints."
             % (runs, format(n, ",")), ""]
    lines += table(["variant", "converter", "input", "input MB", "wall s", "cpu s", "peak RSS MiB", "output MB",
                    "assimp's wall ÷ this", "assimp's cpu ÷ this", "this RSS ÷ assimp's", "validator"], rows,
                   right=range(3, 11))
    lines += ["", "Runs (wall s): " + "; ".join(
        "%s %s %s" % (v, k, " ".join("%.2f" % x["wall_s"] for x in b.rec.series["convert.%s.%s" % (v, k)].runs))
        for v in variants for k, *_ in converters(v))]
    b.section("convert", "Conversion to .glb", lines)
    m = b.info["machine"]
    cores = m["cores"] or 1
    where = "%d cores, %s" % (cores, m["cpu_model"])
    for v in variants:
        A = b.rec.series["convert.%s.assimp" % v]
        O = b.rec.series.get("convert.%s.obj2gltf" % v)
        for key, form in (("gdl_poly", "polygons"), ("gdl_tmesh", "tmesh")):
            if key not in [c[0] for c in converters(v)]:
                continue
            g = b.rec.series["convert.%s.%s" % (v, key)]
            speed, memory = POLYGON_TARGETS(cores) if form == "polygons" else (4, 0.5)
            b.target("convert", "%s, %s: faster than assimp export (wall; %s)" % (v, form, where),
                     ratio(A.wall, g.wall, WALL_S), ">=", speed, machine=MACHINE(m))
            b.target("convert", "%s, %s: peak memory ÷ assimp export's (%s)" % (v, form, where),
                     ratio(g.rss, A.rss, RSS_MIB), "<=", memory, machine=MACHINE(m))
            if O is not None:
                b.target("convert", "%s, %s: faster than obj2gltf (wall)" % (v, form),
                         ratio(O.wall, g.wall, WALL_S), ">=", 8)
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
    rows = []
    for k, label, *_ in cmds:
        s = b.rec.series["obj." + k]
        vs = {"wall": ratio(A.wall, s.wall, WALL_S), "rss": ratio(s.rss, A.rss, RSS_MIB)}
        s.info["vs_assimp"] = {k: as_json(x) for k, x in vs.items()}
        rows.append([label, s.info["input"], f(s.wall), f(s.cpu), "%.0f" % s.rss,
                     f(s.runs[-1]["output_bytes"] / 1e6, 1), fr(vs["wall"]), fr(vs["rss"])])
    lines = ["Median of %d runs, %s triangles (plain), interleaved. No target: shown beside the .glb figures."
             % (runs, format(n, ",")), ""]
    lines += table(["converter", "input", "wall s", "cpu s", "peak RSS MiB", "output MB", "assimp's wall ÷ this",
                    "this RSS ÷ assimp's"], rows)
    b.section("obj", "Conversion to .obj", lines)
