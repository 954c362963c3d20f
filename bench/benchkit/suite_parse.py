"""parse: gdlinfo's parse and lowering of 2M triangles of polygon-heavy
NPSGDL2, beside tinyobjloader and assimp reading the same geometry as OBJ,
with cat and wc -l as the floor; and gdlinfo's memory at two model sizes and
on a padded text (issue 2, "Speed")."""
import os
import re

from .context import f, fr, mb, table
from .measure import EXACT, RSS_MIB, WALL_S, Failure, ratio, warm_cache

PAD = (b"/* padding padding padding padding padding padding padding padding padding padding padding"
       b" padding padding */\n// a line comment, padding too: padding, padding, padding, padding,"
       b" padding, padding, padding, padding\n \t \t          \t  \t      \t\n")


def padded_copy(src, dst):
    """The same model as src with ~3.9x the text: before every polygon a block
    comment, a line comment and a line of blanks and tabs."""
    with open(src, "rb") as fi, open(dst, "wb") as fo:
        for line in fi:
            if line == b"polygon 3\n":
                fo.write(PAD)
            fo.write(line)


def run(b):
    n = b.pick(2000000, 2000000, 2000)
    poly, obj = b.terrain(n, "polygons", obj=True)
    tmesh, _ = b.terrain(n, "tmesh")
    small, _ = b.terrain(n // 4, "polygons")
    n, n_small = b.triangles[poly], b.triangles[small]
    tiny = b.path("tiny.gdl")
    b.helper([b.bin["gdl_terrain_gen"], "-c", 1, "--mesh", "polygons", "-o", tiny], "generating tiny.gdl")
    pad = b.path("pad_%d.gdl" % n)
    padded_copy(poly, pad)
    gi = b.bin["gdlinfo"]
    report, report_pad = b.helper([gi, poly], "gdlinfo"), b.helper([gi, pad], "gdlinfo")
    if report != report_pad:
        raise Failure("the padded file does not give the same model as %s:\n%s\n%s" % (poly, report, report_pad))
    m = re.search(r"^triangles:\s+(\d+)$", report, re.M)
    if not m or int(m.group(1)) != n or not re.search(r"^warnings:\s+0$", report, re.M):
        raise Failure("%s is not %d triangles without warnings:\n%s" % (poly, n, report))
    tinyobj = b.bin.get("tinyobj_parse")
    if not tinyobj:
        raise Failure("%s/bench/tinyobj_parse is not built (it needs Debian's libtinyobjloader-dev, installed by "
                      "tools/setup-deps.sh; then cmake -S . -B build && cmake --build build --target tinyobj_parse)"
                      % b.build)
    warm_cache([poly, obj, tmesh, small, tiny, pad])

    runs = b.runs(5, 3)
    cmds = [("cat", "cat > /dev/null", ["cat", poly], poly),
            ("wc", "wc -l", ["wc", "-l", poly], poly),
            ("gdlinfo", "**gdlinfo**", [gi, poly], poly)]
    cmds.append(("tinyobj", "tinyobjloader (ObjReader, triangulate)", [tinyobj, obj], obj))
    if not b.quick:
        cmds.append(("assimp_info", "assimp info (default post-processing)", ["assimp", "info", obj], obj))
    cmds += [("gdlinfo_tmesh", "gdlinfo (tmesh strips)", [gi, tmesh], tmesh),
             ("assimp_raw", "assimp info -r (raw import)", ["assimp", "info", obj, "-r"], obj),
             ("gdlinfo_pad", "gdlinfo (padded text)", [gi, pad], pad),
             ("gdlinfo_small", "gdlinfo (a quarter of the model)", [gi, small], small),
             ("gdlinfo_tiny", "gdlinfo (2 triangles)", [gi, tiny], tiny)]
    b.log("== parse: %d rounds of %d commands on %s triangles" % (runs, len(cmds), format(n, ",")))
    for r in range(runs):
        for name, label, argv, inp in cmds:
            b.rec.measure("parse." + name, label, argv, input=inp.rsplit("/", 1)[-1], input_bytes=_size(inp))
        b.log("   round %d/%d: gdlinfo %.3f s%s" % (r + 1, runs, b.rec.series["parse.gdlinfo"].runs[-1]["wall_s"],
              ", tinyobjloader %.3f s" % b.rec.series["parse.tinyobj"].runs[-1]["wall_s"]))

    S = lambda k: b.rec.series["parse." + k]  # noqa: E731
    ref = S("gdlinfo").wall
    rows = []
    for name, label, _, inp in cmds[:-3]:
        s = S(name)
        tri = "-" if name in ("cat", "wc") else fr(ratio(n / 1e6, s.wall, WALL_S, EXACT))
        rows.append([label, inp.rsplit("/", 1)[-1], f(mb(inp), 1), f(s.wall, 3), f(s.cpu),
                     fr(ratio(mb(inp), s.wall, WALL_S, EXACT), 0), tri, "%.0f" % s.rss,
                     fr(ratio(s.wall, ref, WALL_S), 3)])
    lines = ["Median of %d runs, %s triangles, interleaved." % (runs, format(n, ",")), ""]
    lines += table(["command", "input", "MB", "wall s", "cpu s", "MB/s", "M triangles/s", "peak RSS MiB",
                    "wall ÷ gdlinfo's"], rows, right=range(2, 9))
    base = S("gdlinfo_tiny").rss
    mrows = []
    for name, what, tri in (("gdlinfo_tiny", "2-triangle file (the empty-model baseline)", 2),
                            ("gdlinfo_small", "polygons, compact", n_small), ("gdlinfo", "polygons, compact", n),
                            ("gdlinfo_pad", "polygons, padded with comments and blanks", n),
                            ("gdlinfo_tmesh", "tmesh strips (shared strip vertices)", n)):
        s = S(name)
        per = (lambda v: "%.0f" % v) if tri > 100 else (lambda v: "-")
        mrows.append([what, f(s.info["input_bytes"] / 1e6, 1), tri, f(s.rss, 1), per(s.rss * 1048576 / tri),
                      per((s.rss - base) * 1048576 / tri)])  # ÷ a count, not a measured figure
    lines += ["", "Memory of gdlinfo (median peak RSS):", ""]
    lines += table(["input", "text MB", "triangles", "peak RSS MiB", "bytes / triangle",
                    "(RSS − baseline) bytes / triangle"], mrows)
    b.section("parse", "Parsing (gdlinfo: parse and lower)", lines)

    b.target("parse", "gdlinfo parses and lowers polygon-heavy NPSGDL2 (MB/s)", ratio(mb(poly), ref, WALL_S, EXACT),
             ">=", 100, " MB/s")
    b.target("parse", "gdlinfo (polygons, %.0f MB) faster than tinyobjloader on the same geometry as OBJ"
             " (%.0f MB; tinyobjloader's wall ÷ gdlinfo's)" % (mb(poly), mb(obj)), ratio(S("tinyobj").wall, ref, WALL_S), ">", 1)
    b.target("parse", "memory follows the model, not the text: %.1fx the text, peak RSS ratio"
             % (_size(pad) / _size(poly)), ratio(S("gdlinfo_pad").rss, S("gdlinfo").rss, RSS_MIB), "<=", 1.10)
    b.target("parse", "memory proportional to the model: %.1fx the triangles, RSS above the baseline grows"
             % (n / n_small),
             ratio(S("gdlinfo").rss - base, S("gdlinfo_small").rss - base, RSS_MIB), "in", (3, 5))


def _size(p):
    return os.path.getsize(p)
