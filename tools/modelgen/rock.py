"""A unit rock for the terrain: a lumpy, flat-bottomed icosphere of radius
about 1, instanced (scaled, turned, placed) by test_floor.gdl."""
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
    kept = [f for f in faces if any(lumpy[i][1] > -0.3 for i in f)]
    for a, b, c in kept:  # the faces flattened into y = -0.3 make way for the base
        g.polygon([lumpy[a], lumpy[b], lumpy[c]])
    rim = base_outline(kept)
    g.comment("The flat base: the outline of the flattened faces, one %s\n"
              "%d-gon (hidden under the floor); with it the rock is closed."
              % ("convex" if convex([lumpy[i] for i in rim]) else "concave", len(rim)))
    g.polygon([lumpy[i] for i in rim], normal=(0, -1, 0))
    return g


def convex(pts):
    """Whether the polygon pts (in a plane y = const) turns the same way at every vertex."""
    turns = [(b[0] - a[0]) * (c[2] - b[2]) - (b[2] - a[2]) * (c[0] - b[0])
             for a, b, c in zip(pts[-1:] + pts[:-1], pts, pts[1:] + pts[:1])]
    return all(t > 0 for t in turns) or all(t < 0 for t in turns)


def base_outline(kept):
    """The one loop of edges that only one kept face uses, in the order that
    turns the base's front away from the kept faces (down): each edge a -> b
    of a face is b -> a in the base."""
    edges = {(f[k], f[(k + 1) % 3]) for f in kept for k in range(3)}
    after = {b: a for a, b in edges if (b, a) not in edges}
    loop = [next(iter(sorted(after)))]
    while after[loop[-1]] != loop[0]:
        loop.append(after[loop[-1]])
    assert len(loop) == len(after), "the base is not one loop"
    return loop
