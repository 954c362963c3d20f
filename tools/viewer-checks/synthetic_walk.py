"""Writes a synthetic Aquarobot walk as a posture file for gdl2gltf --animate.

  python3 tools/viewer-checks/synthetic_walk.py SECONDS RATE > walk.json

The same walk as tests/record/synthetic_walk.hpp: every leg's joints swing
sinusoidally (the two tripods in opposite phase), the body moves north at
30 cm/s while it bobs, yaws and rolls a little, and the foot pads follow it.
The rest values are the Aquarobot's (docs/assembly.md): hip 3.306437 and
knee 86.461324 degrees, the body 102 cm up, the pads 109 cm out and 3 cm up
(robotics axes: X north, Y east, Z down).
"""
import json
import math
import sys

HIP_REST, KNEE_REST = 3.306437, 86.461324


def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]


def axis_quat(axis, deg):
    h = math.radians(deg) / 2
    q = [0.0, 0.0, 0.0, math.cos(h)]
    q[axis] = math.sin(h)
    return q


def sample(t):
    w = 2 * math.pi * 0.8
    joints = {}
    for leg in range(1, 7):
        phase = 0 if leg % 2 else math.pi
        n = f"leg{leg}"
        joints[n + ".shoulder"] = 12 * math.sin(w * t + phase)
        joints[n + ".hip"] = HIP_REST + 8 * math.sin(w * t + phase + 0.5)
        joints[n + ".knee"] = KNEE_REST + 6 * math.cos(w * t + phase)
    body_q = quat_mul(axis_quat(2, 5 * math.sin(w * t)), axis_quat(0, 2 * math.cos(w * t)))
    free = {"body": {"translation": [30 * t, 0, -102 - 4 * math.sin(2 * w * t)], "rotation": body_q}}
    for leg in range(1, 7):
        a = math.radians(60 * (leg - 1))
        free[f"leg{leg}.foot"] = {"translation": [109 * math.cos(a) + 30 * t, 109 * math.sin(a), -3]}
    return {"t": t, "joints": joints, "free": free}


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    seconds, rate = float(sys.argv[1]), float(sys.argv[2])
    n = round(seconds * rate)
    json.dump({"samples": [sample(i / rate) for i in range(n + 1)]}, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
