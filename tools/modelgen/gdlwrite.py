"""Writing NPSGDL2 text (/work/shared/NPSGDL2.md) from Python geometry.

The model generators build parts from a few solids (cylinders, cones, boxes,
spheres, discs) placed in explicit frames, and emit them with the primitive
that suits each: qstrips and tmeshes for the round sides, tmesh fans (with
`swap`) for discs, polygons for flat faces. Winding is counter-clockwise seen
from outside, as IRIS GL's front faces are.
"""
import math
import os


def num(x):
    """A number as short as it can be written exactly to 1e-4."""
    s = "%.4f" % x
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(p):
    return " ".join(num(c) for c in p)


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    n = math.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
    return (a[0] / n, a[1] / n, a[2] / n)


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
NX, NY, NZ = (-1, 0, 0), (0, -1, 0), (0, 0, -1)


class Frame:
    """A right-handed frame: origin o, axes u, v, w (w = u x v)."""

    def __init__(self, o=(0, 0, 0), u=X, v=Y):
        self.o, self.u, self.v = o, u, v
        self.w = cross(u, v)

    def at(self, a, b, c):
        return add(self.o, add(mul(self.u, a), add(mul(self.v, b), mul(self.w, c))))

    def dir(self, a, b, c):
        return add(mul(self.u, a), add(mul(self.v, b), mul(self.w, c)))


def axis_frame(origin, axis):
    """A frame whose w is the given axis ('x', 'y', 'z', '-x', '-y', '-z')."""
    table = {"x": (Y, Z), "y": (Z, X), "z": (X, Y), "-x": (Z, Y), "-y": (X, Z), "-z": (Y, X)}
    u, v = table[axis]
    return Frame(origin, u, v)


class Gdl:
    """Accumulates the text of one NPSGDL2 file."""

    def __init__(self):
        self.out = []

    def raw(self, text):
        self.out.append(text)

    def comment(self, text):
        for line in text.splitlines():
            self.out.append("// " + line if line else "//")

    def block(self, text):
        self.out.append("/* " + text.replace("\n", "\n   ") + " */")

    def _prim(self, kind, verts, normal=None, vnormals=None, texcoords=None, swaps=()):
        head = "%s %d" % (kind, len(verts))
        if normal is not None:
            head += " normal " + vec(normal)
        if vnormals is not None:
            head += " vertexnormals"
        if texcoords is not None:
            head += " texcoords"
        self.out.append(head)
        for i, p in enumerate(verts):
            if i in swaps:
                self.out.append("  swap")
            f = vec(p)
            if vnormals is not None:
                f += "   " + vec(vnormals[i])
            if texcoords is not None:
                f += "   " + num(texcoords[i][0]) + " " + num(texcoords[i][1])
            self.out.append("  " + f)

    def polygon(self, verts, normal=None, vnormals=None, texcoords=None):
        self._prim("polygon", verts, normal, vnormals, texcoords)

    def tmesh(self, verts, vnormals=None, texcoords=None, swaps=()):
        self._prim("tmesh", verts, None, vnormals, texcoords, swaps)

    def qstrip(self, verts, vnormals=None, texcoords=None):
        self._prim("qstrip", verts, None, vnormals, texcoords)

    def line(self, verts):
        self._prim("line", verts)

    def closedline(self, verts):
        self._prim("closedline", verts)

    def text(self):
        return "\n".join(self.out) + "\n"

    def save(self, path):
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(self.text())
        os.replace(tmp, path)


# ---- solids -------------------------------------------------------------

def ring(f, r, h, n, a0=0.0):
    return [f.at(r * math.cos(a0 + 2 * math.pi * i / n), r * math.sin(a0 + 2 * math.pi * i / n), h)
            for i in range(n)]


def side(g, f, r0, r1, h0, h1, n, kind="qstrip", smooth=True):
    """The side of a cone frustum about f.w from (r0 at h0) to (r1 at h1)."""
    verts, normals = [], []
    for i in range(n + 1):
        a = 2 * math.pi * (i % n) / n
        c, s = math.cos(a), math.sin(a)
        radial = f.dir(c, s, 0)
        nrm = norm(add(mul(radial, h1 - h0), mul(f.w, r0 - r1)))
        verts += [f.at(r1 * c, r1 * s, h1), f.at(r0 * c, r0 * s, h0)]  # top first: faces outward
        normals += [nrm, nrm]
    if kind == "qstrip":
        g.qstrip(verts, normals if smooth else None)
    else:
        g.tmesh(verts, normals if smooth else None)


def disc(g, f, r, h, n, up=True, kind="polygon", r_inner=0.0):
    """A disc (or an annulus when r_inner > 0) at height h facing +w (up) or -w."""
    nrm = f.w if up else mul(f.w, -1)
    if r_inner > 0:
        verts = []
        for i in range(n + 1):
            a = 2 * math.pi * (i % n) / n
            c, s = math.cos(a), math.sin(a)
            inner, outer = f.at(r_inner * c, r_inner * s, h), f.at(r * c, r * s, h)
            verts += [inner, outer] if up else [outer, inner]
        g.qstrip(verts, [nrm] * len(verts))
        return
    pts = ring(f, r, h, n)
    if not up:
        pts = [pts[0]] + pts[:0:-1]
    if kind == "polygon":
        g.polygon(pts, normal=nrm)
    else:
        # A fan as an IRIS GL tmesh: centre, v0, swap, v1, swap, v2 ... each
        # swap brings the centre back as the newer register.
        verts = [f.at(0, 0, h)] + pts + [pts[0]]
        g.tmesh(verts, [nrm] * len(verts), swaps=tuple(range(2, len(verts))))


def cylinder(g, f, r, h0, h1, n, caps=(True, True), kind="qstrip", cap_kind="polygon", r1=None):
    r1 = r if r1 is None else r1
    side(g, f, r, r1, h0, h1, n, kind)
    if caps[0]:
        disc(g, f, r, h0, n, up=False, kind=cap_kind)
    if caps[1]:
        disc(g, f, r1, h1, n, up=True, kind=cap_kind)


def box(g, lo, hi, frame=None):
    """An axis-aligned box (in `frame`, default the file's axes), six quads."""
    f = frame or Frame()
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    faces = [
        ((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1), (1, 0, 0)),
        ((x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0), (-1, 0, 0)),
        ((x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (0, 1, 0)),
        ((x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1), (0, -1, 0)),
        ((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1), (0, 0, 1)),
        ((x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0), (0, 0, -1)),
    ]
    for a, b, c, d, n in faces:
        g.polygon([f.at(*a), f.at(*b), f.at(*c), f.at(*d)], normal=f.dir(*n))


def sphere(g, centre, r, nlat, nlon):
    """A UV sphere: a tmesh strip per latitude band, the polar caps as tmesh
    fans (a strip there would hold zero-area triangles at the pole)."""
    f = Frame(centre)

    def point(t, a):
        n = (math.cos(t) * math.cos(a), math.cos(t) * math.sin(a), math.sin(t))
        return f.at(*mul(n, r)), n

    lat = [math.pi * j / nlat - math.pi / 2 for j in range(nlat + 1)]
    lon = [2 * math.pi * (i % nlon) / nlon for i in range(nlon + 1)]
    for j in range(1, nlat - 1):
        verts, normals = [], []
        for a in lon:
            for t in (lat[j + 1], lat[j]):  # upper first: outward, as in side()
                p, n = point(t, a)
                verts.append(p)
                normals.append(n)
        g.tmesh(verts, normals)
    for pole, t, order in ((-1, lat[1], lon[::-1]), (1, lat[nlat - 1], lon)):
        c, cn = point(pole * math.pi / 2, 0.0)
        ring_pts = [point(t, a) for a in order]
        verts = [c] + [p for p, _ in ring_pts]
        normals = [cn] + [n for _, n in ring_pts]
        g.tmesh(verts, normals, swaps=tuple(range(2, len(verts))))


def loadmatrix_rows(rot_cols, t):
    """IRIS GL's loadmatrix rows (row vectors, translation in the last row)
    for the column-vector rotation whose columns are rot_cols, and t."""
    rows = []
    for i in range(3):
        rows.append([rot_cols[i][0], rot_cols[i][1], rot_cols[i][2], 0.0])
    rows.append([t[0], t[1], t[2], 1.0])
    return rows


def loadmatrix(g, rot_cols, t):
    rows = loadmatrix_rows(rot_cols, t)
    g.raw("loadmatrix " + "   ".join(" ".join(num(x) for x in r) for r in rows))
