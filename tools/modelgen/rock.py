"""A unit rock for the terrain: a lumpy, flat-bottomed icosphere of radius
about 1, instanced (scaled, turned, placed) by test_floor.gdl."""
import math
import random

from gdlwrite import Gdl, norm


def icosphere(subdivisions):
    t = (1 + 5 ** 0.5) / 2
    verts = [norm(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                               (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache, out = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                cache[key] = len(verts)
                verts.append(norm(tuple((verts[a][k] + verts[b][k]) / 2 for k in range(3))))
            return cache[key]

        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return verts, faces


def rock_unit():
    g = Gdl()
    g.comment("Unit rock: about 1 across each way, its base cut flat at y = -0.3 so\n"
              "it sits on the floor when sunk a little. Faceted: face normals only.\n"
              "The texgen plane acts on these unit coordinates, before the\n"
              "instance's matrix, so the texture grows with the rock.")
    rng = random.Random(7)
    verts, faces = icosphere(1)
    lumpy = []
    for v in verts:
        r = 1.0 + rng.uniform(-0.12, 0.12)
        lumpy.append((v[0] * r, max(-0.3, v[1] * r), v[2] * r))
    g.raw("setmaterial rock")
    g.raw("settexture rock")
    g.raw("settexenv modulate_env")
    g.raw("texgen linear 0.5 0 0.2 0.5   0 0.5 0.3 0.5")
    for a, b, c in faces:
        if all(lumpy[i][1] <= -0.3 for i in (a, b, c)):
            continue  # under the floor: never seen
        g.polygon([lumpy[a], lumpy[b], lumpy[c]])
    g.comment("The flat base, one convex polygon (it is hidden under the floor).")
    rim = sorted({i for f in faces for i in f if lumpy[i][1] <= -0.3},
                 key=lambda i: -math.atan2(lumpy[i][2], lumpy[i][0]))
    g.polygon([lumpy[i] for i in rim], normal=(0, -1, 0))
    return g
