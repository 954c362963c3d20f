"""The Aquarobot's articulated parts, each in its own joint frame.

Frames follow the thesis' Figure 8 (pfaqua.C's SCS/DCS chain): the joint
axis is the part's local Z and the next joint lies on its local X at the link
length. The torso, shoulder links, camera base and foot pads use the robotics
frame (Z down); a pitch link's frame has Y up at a zero angle. Centimetres.
"""
import math

from gdlwrite import (Frame, Gdl, X, Y, NY, axis_frame, box, cylinder, disc, loadmatrix, num,
                      side, sphere, vec)

LINK0, LINK1, LINK2, LINK3, LINK4 = 37.5, 20.0, 52.0, 102.0, 3.0
PAD_RADIUS = 22.5
BOOM_BASE_HEIGHT, BOOM_LINK1, BOOM_LINK2 = 87.0, 5.0, 45.0
TORSO_RADIUS, TORSO_TOP, TORSO_BOTTOM = 30.0, 75.0, 12.0
TORSO_LID_TOP, TORSO_LID_RADIUS = 82.0, 12.0


def up_frame(o=(0, 0, 0)):
    """In a Z-down frame: w points up (-Z), so heights h are -z."""
    return Frame(o, X, NY)


def pin(g, centre, axis, radius, half_length):
    """A pin from the unit joint_pin.gdl (a unit cylinder on Z), placed by
    the matrix stack: scale, then rotate onto the axis, then translate."""
    g.raw("pushmatrix")
    g.raw("  scale %s %s %s" % (num(radius), num(radius), num(half_length)))
    if axis == "x":
        g.raw("  rotate 90 y")
    elif axis == "y":
        g.raw("  rotate -90 x")
    g.raw("  translate " + vec(centre))
    g.raw('  loadunit "joint_pin.gdl"')
    g.raw("popmatrix")


def joint_pin():
    g = Gdl()
    g.comment("A unit pin: radius 1 on the Z axis, z from -1 to 1. The parts scale it\n"
              "non-uniformly, which the loader must carry into the normals.")
    g.raw("setmaterial joint_steel")
    cylinder(g, axis_frame((0, 0, 0), "z"), 1.0, -1.0, 1.0, 16)
    return g


def torso(detail):
    g = Gdl()
    n = 48 if detail == "H" else 12
    f = up_frame()
    g.comment("Pressure hull: a cylinder from 12 cm below the shoulder plane to 75 cm\n"
              "above it, a conical lid to the camera-boom seat at 82 cm.")
    g.raw("setmaterial hull_yellow")
    kind = "tmesh" if detail == "H" else "qstrip"
    side(g, f, TORSO_RADIUS, TORSO_RADIUS, -TORSO_BOTTOM, TORSO_TOP, n, kind)
    side(g, f, TORSO_RADIUS, TORSO_LID_RADIUS, TORSO_TOP, TORSO_LID_TOP, n, kind)
    disc(g, f, TORSO_LID_RADIUS, TORSO_LID_TOP, n, up=True, kind="fan" if detail == "H" else "polygon")
    disc(g, f, TORSO_RADIUS, -TORSO_BOTTOM, n, up=False)
    g.comment("Shoulder flange: the ring the six shoulder joints mount on (radius 36,\n"
              "the joints' axes at 37.5).")
    g.raw("setmaterial frame_grey")
    side(g, f, 36, 36, -4, 4, n, "qstrip")
    disc(g, f, 36, 4, n, up=True, r_inner=TORSO_RADIUS)
    disc(g, f, 36, -4, n, up=False, r_inner=TORSO_RADIUS)
    if detail == "H":
        g.comment("Reinforcing bands of the hull.")
        for h0 in (18.0, 68.0):
            side(g, f, 31, 31, h0, h0 + 3, n, "qstrip")
            disc(g, f, 31, h0 + 3, n, up=True, r_inner=TORSO_RADIUS)
            disc(g, f, 31, h0, n, up=False, r_inner=TORSO_RADIUS)
        g.comment("Lifting eyes on the lid, between the legs.")
        for k in range(3):
            a = math.radians(30 + 120 * k)
            c = (22 * math.cos(a), 22 * math.sin(a), -79.0)
            pin(g, c, "z", 1.6, 2.5)
    return g


def shoulder(detail):
    g = Gdl()
    n = 24 if detail == "H" else 8
    g.comment("Joint 1 (yaw) turns about Z, the vertical (Z down). Joint 2's axis is\n"
              "this frame's Y, at x = %g." % LINK1)
    g.raw("setmaterial frame_grey")
    cylinder(g, up_frame(), 6.5, -7, 7, n)
    box(g, (4, -5, -4.5), (13, 5, 4.5))
    for y0, y1 in ((7.5, 9.5), (-9.5, -7.5)):
        box(g, (11, y0, -4.5), (LINK1, y1, 4.5))
        cylinder(g, axis_frame((LINK1, 0, 0), "y"), 6.5, y0, y1, n)
    box(g, (11, -7.5, -4.5), (13, 7.5, 4.5))
    pin(g, (LINK1, 0, 0), "y", 2.0, 10.5)
    if detail == "H":
        g.comment("Yaw drive housing above the hub.")
        g.raw("setmaterial drive_black")
        cylinder(g, up_frame(), 4.5, 7, 13, n)
    return g


def upper_leg(detail):
    g = Gdl()
    n = 24 if detail == "H" else 8
    g.comment("Joint 2 (pitch) turns about Z; the link runs along X to joint 3 at\n"
              "x = %g; Y is up when the angle is 0." % LINK2)
    g.raw("setmaterial frame_grey")
    cylinder(g, axis_frame((0, 0, 0), "z"), 6, -7, 7, n)
    box(g, (5, -5, -4), (LINK2 - 9, 5, 4))
    for z0, z1 in ((7.5, 9.5), (-9.5, -7.5)):
        box(g, (LINK2 - 9, -4.5, z0), (LINK2, 4.5, z1))
        cylinder(g, axis_frame((LINK2, 0, 0), "z"), 6, z0, z1, n)
    box(g, (LINK2 - 9, -4.5, -7.5), (LINK2 - 7, 4.5, 7.5))
    pin(g, (LINK2, 0, 0), "z", 2.0, 10.5)
    if detail == "H":
        g.comment("Knee actuator along the top of the link, with its two mounts.")
        g.raw("setmaterial drive_black")
        cylinder(g, axis_frame((0, 8.5, 0), "x"), 3.2, 9, 40, n)
        cylinder(g, axis_frame((0, 8.5, 0), "x"), 1.4, 40, 47, 12)
        g.raw("setmaterial frame_grey")
        box(g, (10, 5, -2), (14, 6, 2))
        box(g, (37, 5, -2), (41, 6, 2))
    return g


def lower_leg(detail):
    g = Gdl()
    n = 20 if detail == "H" else 6
    g.comment("Joint 3 (knee) turns about Z; the leg runs along X to the ball joint's\n"
              "centre at x = %g (its DCS turns 180 + the thesis' knee angle)." % LINK3)
    g.raw("setmaterial frame_grey")
    if detail == "H":
        cylinder(g, axis_frame((0, 0, 0), "z"), 6, -7, 7, n)
    else:
        box(g, (-6, -6, -7), (6, 6, 7))
    tube = axis_frame((0, 0, 0), "x")
    side(g, tube, 4.2, 3.0, 5, LINK3 - 6, n, "qstrip" if detail == "M" else "tmesh")
    g.comment("Socket of the ball joint (the ball belongs to the foot pad).")
    side(g, tube, 3.0, 4.0, LINK3 - 6, LINK3 - 2.2, n)
    disc(g, tube, 4.0, LINK3 - 2.2, n, up=True)
    if detail == "H":
        g.raw("setmaterial drive_black")
        for x0 in (20.0, 60.0):
            r = 4.2 + (3.0 - 4.2) * (x0 - 5) / (LINK3 - 11)
            cylinder(g, tube, r + 0.6, x0, x0 + 4, n)
    return g


def foot_pad():
    g = Gdl()
    g.comment("The ball joint and foot pad, hung from the world (thesis: the foot pad's\n"
              "frame is attached to the world so terrain alone orients it). Origin: the\n"
              "ball joint's centre; Z down; the sole %g cm below, radius %g." % (LINK4, PAD_RADIUS))
    g.raw("bounds -22.5 -22.5 -2.6 22.5 22.5 3")
    g.raw("origin 0 0 0")
    g.raw("setmaterial joint_steel")
    sphere(g, (0, 0, 0), 2.5, 8, 16)
    f = up_frame()
    g.raw("setmaterial frame_grey")
    side(g, f, 8.0, 3.0, -1.0, 0.8, 24)
    g.raw("setmaterial pad_rubber")
    n = 48
    disc(g, f, 21.5, -1.0, n, up=True)
    side(g, f, PAD_RADIUS, 21.5, -1.8, -1.0, n)
    side(g, f, PAD_RADIUS, PAD_RADIUS, -LINK4, -1.8, n)
    g.comment("Sole: one tmesh fan (swaptmesh brings the centre back each vertex).")
    disc(g, f, PAD_RADIUS, -LINK4, n, up=False, kind="fan")
    return g


def camera_base():
    g = Gdl()
    g.comment("Boom base (dial 0): turns about Z (down) on the lid, 87 cm above the\n"
              "torso origin; link 1's pivot is on this frame's Y axis at x = %g." % BOOM_LINK1)
    f = up_frame()
    g.raw("setmaterial frame_grey")
    cylinder(g, f, 12, -5, -1, 32)
    g.raw("setmaterial drive_black")
    for y0, y1 in ((6.2, 8.2), (-8.2, -6.2)):
        box(g, (BOOM_LINK1 - 5, y0, -2.0), (BOOM_LINK1 + 5, y1, 1.0))
        cylinder(g, axis_frame((BOOM_LINK1, 0, 0), "y"), 5, y0, y1, 20)
    return g


def camera_link1():
    g = Gdl()
    g.comment("Boom link 1 (dial 1): pitches about Z; runs along X to link 2's pivot\n"
              "at x = %g." % BOOM_LINK2)
    g.raw("setmaterial hull_yellow")
    cylinder(g, axis_frame((0, 0, 0), "z"), 4.5, -6.0, 6.0, 20)
    cylinder(g, axis_frame((0, 0, 0), "x"), 2.5, 3.5, BOOM_LINK2 - 3, 16)
    for z0, z1 in ((4.0, 5.5), (-5.5, -4.0)):
        cylinder(g, axis_frame((BOOM_LINK2, 0, 0), "z"), 4.0, z0, z1, 16)
        box(g, (BOOM_LINK2 - 7, -2.5, z0), (BOOM_LINK2, 2.5, z1))
    box(g, (BOOM_LINK2 - 8, -2.5, -5.5), (BOOM_LINK2 - 6.5, 2.5, 5.5))
    return g


def camera_link2():
    g = Gdl()
    g.comment("Boom link 2 (dial 2): the camera, tilting about Z; it looks along +X.")
    g.raw("setmaterial drive_black")
    cylinder(g, axis_frame((0, 0, 0), "z"), 3.5, -3.9, 3.9, 16)
    box(g, (-5, -6, -3.8), (17, 6, 3.8))
    cylinder(g, axis_frame((0, 0, 0), "x"), 3.3, 17, 22, 20, caps=(False, False))
    g.raw("setmaterial lens_glass")
    disc(g, axis_frame((0, 0, 0), "x"), 3.3, 22, 20, up=True)
    g.raw("setmaterial lamp_white")
    cylinder(g, axis_frame((0, 7.5, 0), "x"), 1.5, 5, 14, 12)
    return g


def tether_stub():
    """The tether's connector and the first metre of cable. The connector
    leans out 35 degrees, placed with a loadmatrix (the format's only way to
    give a whole matrix), and the cable's far part is a line strip."""
    g = Gdl()
    g.comment("Tether stub on the lid, behind the boom: frame X points away from the\n"
              "torso axis, Z down (the torso's axes turned about Z).")
    a = math.radians(35)
    # Column-vector rotation about Y by -35 deg in this Z-down frame leans
    # the connector's up (-Z) toward +X; its columns are the images of X, Y, Z.
    cols = [(math.cos(a), 0, math.sin(a)), (0, 1, 0), (-math.sin(a), 0, math.cos(a))]
    g.raw("pushmatrix")
    loadmatrix(g, cols, (0, 0, 0))
    g.raw("setmaterial frame_grey")
    cylinder(g, up_frame(), 4, 0, 5, 16)
    g.raw("setmaterial tether_orange")
    pts = []
    for i in range(9):  # an arc of radius 30, from straight up to 40 degrees out
        t = math.radians(40) * i / 8
        pts.append((30 - 30 * math.cos(t), 0, -(5 + 30 * math.sin(t))))
    for i in range(len(pts) - 1):
        p0, p1 = pts[i], pts[i + 1]
        d = (p1[0] - p0[0], 0, p1[2] - p0[2])
        ln = math.hypot(d[0], d[2])
        w = (d[0] / ln, 0, d[2] / ln)
        fr0 = Frame(p0, (w[2], 0, -w[0]), Y)  # u x v = w: u = v x w
        verts = []
        for k in range(13):
            b = 2 * math.pi * (k % 12) / 12
            for base in (p1, p0):
                q = (base[0] + 1.8 * (math.cos(b) * fr0.u[0]), 1.8 * math.sin(b),
                     base[2] + 1.8 * (math.cos(b) * fr0.u[2]))
                verts.append(q)
        g.qstrip(verts)
    g.comment("The rest of the 100 m tether, trailing off: a line strip.")
    end = pts[-1]
    g.line([(end[0] + 12 * i, 0.3 * i * i, end[2] - 10 * i - 0.6 * i * i) for i in range(7)])
    g.raw("popmatrix")
    return g
