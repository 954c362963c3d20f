"""Leg number plates 1-6: numerals as flat polygons, most of them concave.

A numeral is drawn as thick strokes: each stroke's outline (its centre line
offset both ways, mitred at the corners) is one simple polygon, concave
wherever the stroke turns. "1" and "7" are outlined by hand. The plate is a
decal base with the numeral as its layers, as IRIS GL drew lettering on a
face without z-fighting.
"""
import math

from gdlwrite import Gdl

W = 0.18          # stroke width, in units of the numeral's height
H = W / 2
L, R, T, B, M = -0.4 + H, 0.4 - H, 1 - H, H, 0.5

HAND = {
    "1": [(-0.25, 0), (0.29, 0), (0.29, 0.18), (0.11, 0.18), (0.11, 1.0), (-0.04, 1.0),
          (-0.26, 0.78), (-0.15, 0.68), (-0.07, 0.76), (-0.07, 0.18), (-0.25, 0.18)],
    "7": [(-0.4, 1.0), (-0.4, 0.82), (0.17, 0.82), (-0.2, 0.0), (0.01, 0.0), (0.4, 0.86),
          (0.4, 1.0)],
}

STROKES = {
    "2": [[(-0.4, T), (R, T), (R, M), (L, M), (L, B), (0.4, B)]],
    "3": [[(-0.4, T), (R, T), (R, B), (-0.4, B)], [(-0.15, M), (R, M)]],
    "4": [[(L, 1.0), (L, 0.36), (0.4, 0.36)], [(0.16, 0.72), (0.16, 0.0)]],
    "5": [[(0.4, T), (L, T), (L, M), (R, M), (R, B), (-0.4, B)]],
    "6": [[(0.4, T), (L, T), (L, B), (R, B), (R, M + H)], [(L, M), (R + H, M)]],
}


def _unit(d):
    n = math.hypot(d[0], d[1])
    return (d[0] / n, d[1] / n)


def stroke_outline(path, w=W):
    """The outline of a stroke of width w along path, counter-clockwise."""
    h = w / 2
    dirs = [_unit((b[0] - a[0], b[1] - a[1])) for a, b in zip(path, path[1:])]
    left, right = [], []
    for i, p in enumerate(path):
        if i == 0 or i == len(path) - 1:
            d = dirs[0] if i == 0 else dirs[-1]
            m, s = (-d[1], d[0]), h
        else:
            l0, l1 = (-dirs[i - 1][1], dirs[i - 1][0]), (-dirs[i][1], dirs[i][0])
            m = _unit((l0[0] + l1[0], l0[1] + l1[1]))
            s = h / (m[0] * l0[0] + m[1] * l0[1])  # mitre: reach both offset lines
        left.append((p[0] + m[0] * s, p[1] + m[1] * s))
        right.append((p[0] - m[0] * s, p[1] - m[1] * s))
    return right + left[::-1]


def numeral_polygons(digit):
    if digit in HAND:
        return [HAND[digit]]
    return [stroke_outline(s) for s in STROKES[digit]]


def signed_area(poly):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))


def numplate(digit, height=12.0, plate=(14.0, 18.0), chamfer=1.5):
    g = Gdl()
    g.comment("Number plate %s: in its own frame, face toward +Z, X right, Y up; the\n"
              "assembly mounts it on the hull above leg %s." % (digit, digit))
    hw, hh = plate[0] / 2, plate[1] / 2
    outline = [(-hw + chamfer, -hh), (hw - chamfer, -hh), (hw, -hh + chamfer), (hw, hh - chamfer),
               (hw - chamfer, hh), (-hw + chamfer, hh), (-hw, hh - chamfer), (-hw, -hh + chamfer)]
    g.raw("begindecal")
    g.raw("  setmaterial plate_white")
    g.polygon([(x, y, 0) for x, y in outline], normal=(0, 0, 1))
    g.raw("  setcolor 0.05 0.05 0.06")
    for poly in numeral_polygons(digit):
        assert signed_area(poly) > 0, (digit, poly)
        g.polygon([(x * height, (y - 0.5) * height, 0) for x, y in poly], normal=(0, 0, 1))
    g.raw("enddecal")
    g.comment("Back of the plate, and a border drawn as one line strip.")
    g.raw("setmaterial frame_grey")
    g.polygon([(x, y, -0.3) for x, y in reversed(outline)], normal=(0, 0, -1))
    g.raw("setcolor 0.2 0.2 0.22")
    g.line([(x * 0.93, y * 0.93, 0.05) for x, y in outline + outline[:1]])
    return g
