#!/usr/bin/env python3
"""Writes the benchmarks' "parts" model: many small polygons whose material
changes every few polygons, as NPSGDL2 and as OBJ with its MTL file.

    python3 tools/modelgen/make_parts.py --gdl parts.gdl --obj parts.obj
        [--polygons 20000] [--materials 10] [--run 50]

It stands for a machine part list (as the 1994 robot models are): what it
exercises is the state changes, not the triangle count. The polygons are
small quads in a grid of tiles, each tile tilted a little, with its own four
vertices (nothing shared), so both files hold exactly the same geometry:
POLYGONS quads, the material stepping to the next of MATERIALS every RUN
polygons. The output is the same bytes for the same arguments.
Exit codes: 0 written, 1 usage error, 3 an output could not be written.
"""
import argparse
import math
import os
import sys

# Ten distinct colours (diffuse RGB), cycled when more materials are asked for.
PALETTE = [(0.78, 0.57, 0.11), (0.55, 0.56, 0.58), (0.20, 0.35, 0.70), (0.70, 0.15, 0.12),
           (0.15, 0.55, 0.25), (0.85, 0.80, 0.70), (0.10, 0.10, 0.12), (0.60, 0.30, 0.60),
           (0.90, 0.55, 0.15), (0.30, 0.65, 0.70)]


def fmt(x):
    s = "%.3f" % x
    return "0.000" if s == "-0.000" else s


def quads(count):
    """Yields the four corners of each quad, counter-clockwise seen from +Y."""
    side = max(1, math.ceil(math.sqrt(count)))
    size, gap = 4.0, 1.0                       # cm: 4 cm tiles 1 cm apart
    for k in range(count):
        i, j = k % side, k // side
        x0, z0 = i * (size + gap), j * (size + gap)
        tilt = 0.5 * math.sin(0.7 * i + 1.3 * j)  # each tile leans a little
        h = lambda dx: tilt * dx / size        # noqa: E731 (height along x)
        yield [(x0, h(0), z0 + size), (x0 + size, h(size), z0 + size),
               (x0 + size, h(size), z0), (x0, h(0), z0)]


def write_atomic(path, text):
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", encoding="ascii", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise SystemExit("make_parts.py: cannot write '%s': %s" % (path, e.strerror)) from None


def material(k):
    return "part%d" % k, PALETTE[k % len(PALETTE)]


def gdl_text(a):
    out = ["/* Benchmark \"parts\" model, written by tools/modelgen/make_parts.py: %d quads,\n"
           "   the material changing every %d among %d. */\n" % (a.polygons, a.run, a.materials)]
    for k in range(a.materials):
        name, (r, g, b) = material(k)
        out.append("defmaterial %s\n  ambient %s %s %s\n  diffuse %s %s %s\n  specular 0.3 0.3 0.3\n"
                   "  shininess 20\ndefend\n" % (name, fmt(r * 0.3), fmt(g * 0.3), fmt(b * 0.3), fmt(r), fmt(g), fmt(b)))
    for n, q in enumerate(quads(a.polygons)):
        if n % a.run == 0:
            out.append("setmaterial %s\n" % material((n // a.run) % a.materials)[0])
        out.append("polygon 4\n")
        out.extend("  %s %s %s\n" % (fmt(x), fmt(y), fmt(z)) for x, y, z in q)
    return "".join(out)


def obj_texts(a, mtl_name):
    mtl = ["# Materials of the benchmark \"parts\" model (tools/modelgen/make_parts.py)\n"]
    for k in range(a.materials):
        name, (r, g, b) = material(k)
        mtl.append("newmtl %s\nKa %s %s %s\nKd %s %s %s\nKs 0.300 0.300 0.300\nNs 20\nd 1\nillum 2\n"
                   % (name, fmt(r * 0.3), fmt(g * 0.3), fmt(b * 0.3), fmt(r), fmt(g), fmt(b)))
    obj = ["# Benchmark \"parts\" model (tools/modelgen/make_parts.py), the same geometry as its GDL\n",
           "mtllib %s\n" % mtl_name]
    faces = []
    for n, q in enumerate(quads(a.polygons)):
        obj.extend("v %s %s %s\n" % (fmt(x), fmt(y), fmt(z)) for x, y, z in q)
        if n % a.run == 0:
            faces.append("usemtl %s\n" % material((n // a.run) % a.materials)[0])
        b = 4 * n + 1
        faces.append("f %d %d %d %d\n" % (b, b + 1, b + 2, b + 3))
    return "".join(obj + faces), "".join(mtl)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="Exit codes: 0 written, 1 usage error, 3 an output could not be written.")
    p.add_argument("--gdl", help="NPSGDL2 output (materials defined in it)")
    p.add_argument("--obj", help="OBJ output; its .mtl is written beside it")
    p.add_argument("--polygons", type=int, default=20000)
    p.add_argument("--materials", type=int, default=10)
    p.add_argument("--run", type=int, default=50, help="polygons between material changes")
    try:
        a = p.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 1
    if not a.gdl and not a.obj:
        p.print_usage(sys.stderr)
        print("make_parts.py: give --gdl and/or --obj", file=sys.stderr)
        return 1
    if min(a.polygons, a.materials, a.run) < 1:
        print("make_parts.py: --polygons, --materials and --run must be positive", file=sys.stderr)
        return 1
    try:
        if a.gdl:
            write_atomic(a.gdl, gdl_text(a))
        if a.obj:
            mtl_path = os.path.splitext(a.obj)[0] + ".mtl"
            obj, mtl = obj_texts(a, os.path.basename(mtl_path))
            write_atomic(mtl_path, mtl)
            write_atomic(a.obj, obj)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 3
    print("%d polygons, %d materials, a change every %d" % (a.polygons, a.materials, a.run))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
