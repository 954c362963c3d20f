"""What a recorded walk should show at one time, from its posture file.

  python3 tools/viewer-checks/expected_pose.py WALK.json TIME JOINT [OFFSET] > POSE.json

Reads the posture file that gdl2gltf --animate recorded (docs/recording.md)
and prints, for the viewer checks, the walk's duration and sample count, and
at TIME seconds from its start (linear between samples) the local rotation
of JOINT (a rotation about its local Z by OFFSET + angle degrees; OFFSET is
the joint's offset in the assembly, 0 by default) and the body's local
translation (cm, parent's axes; glTF's axes, before any viewer's Y-up/Z-up
conversion), all as glTF writes them: quaternions x y z w.
"""
import bisect
import json
import math
import sys


def main():
    if len(sys.argv) not in (4, 5):
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    samples = json.load(open(sys.argv[1]))["samples"]
    t, joint = float(sys.argv[2]), sys.argv[3]
    offset = float(sys.argv[4]) if len(sys.argv) == 5 else 0.0
    times = [s["t"] - samples[0]["t"] for s in samples]
    i = max(0, min(len(times) - 2, bisect.bisect_right(times, t) - 1))
    u = 0.0 if len(times) == 1 else (t - times[i]) / (times[i + 1] - times[i])
    a, b = samples[i], samples[min(i + 1, len(samples) - 1)]
    angle = (1 - u) * a["joints"][joint] + u * b["joints"][joint] + offset
    h = math.radians(angle) / 2
    ta, tb = a["free"]["body"]["translation"], b["free"]["body"]["translation"]
    json.dump({
        "duration": times[-1],
        "samples": len(samples),
        "time": t,
        "joint": joint,
        "joint_rotation": [0.0, 0.0, math.sin(h), math.cos(h)],
        "body_translation": [(1 - u) * x + u * y for x, y in zip(ta, tb)],
    }, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
