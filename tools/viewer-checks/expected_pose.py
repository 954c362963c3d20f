"""What a recorded walk should show at one time, from its posture file or log.

  python3 tools/viewer-checks/expected_pose.py WALK.json|WALK.csv TIME JOINT [OFFSET] > POSE.json

Reads the posture file that gdl2gltf --animate recorded (docs/recording.md),
or the CSV log of the aquasim run that recorded the walk (its legN_yaw_deg,
legN_pitch_deg, legN_knee_deg columns are the joints legN.shoulder, legN.hip
and legN.knee; body_x/y/z the body in world cm, turned here into the body
node's local translation under `robotics`, a quarter turn about X), and prints, for the viewer checks, the walk's duration and sample count, and
at TIME seconds from its start (linear between samples) the local rotation
of JOINT (a rotation about its local Z by OFFSET + angle degrees; OFFSET is
the joint's offset in the assembly, 0 by default) and the body's local
translation (cm, parent's axes; glTF's axes, before any viewer's Y-up/Z-up
conversion), all as glTF writes them: quaternions x y z w.
"""
import bisect
import csv
import json
import math
import sys


JOINT_COLUMNS = {"shoulder": "yaw", "hip": "pitch", "knee": "knee"}


def read_csv(path):
    """The log's rows as posture-file samples (the recording's first key is t = 0, the start)."""
    rows = list(csv.DictReader(open(path)))
    samples = []
    for r in rows:
        joints = {}
        for leg in range(1, 7):
            for joint, column in JOINT_COLUMNS.items():
                joints[f"leg{leg}.{joint}"] = float(r[f"leg{leg}_{column}_deg"])
        x, y, z = (float(r[k]) for k in ("body_x", "body_y", "body_z"))
        samples.append({"t": float(r["t"]), "joints": joints, "free": {"body": {"translation": [x, z, -y]}}})
    return samples


def main():
    if len(sys.argv) not in (4, 5):
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    samples = read_csv(sys.argv[1]) if sys.argv[1].endswith(".csv") else json.load(open(sys.argv[1]))["samples"]
    t, joint = float(sys.argv[2]), sys.argv[3]
    offset = float(sys.argv[4]) if len(sys.argv) == 5 else 0.0
    # A posture file's times count from its first sample; aquasim's from the
    # start (t = 0), whose posture the recording holds before the first row.
    base = 0.0 if sys.argv[1].endswith(".csv") else samples[0]["t"]
    times = [s["t"] - base for s in samples]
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
