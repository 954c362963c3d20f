#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ (docs/models.md embeds them): the
# models converted by gdl2gltf and rendered headless by f3d under Xvfb.
#
#   bash tools/render-docs.sh            # after tools/setup-deps.sh and a build
#   GDL_BUILD_DIR=build-docs bash tools/render-docs.sh
#
# Needs only what tools/setup-deps.sh installs (f3d, xvfb, python3 from the
# base system). Everything temporary (wrapper .gdl files, .glb files, the
# lighting environment) goes to a scratch directory that is removed at exit.
# f3d 1.3.1 cannot set its lights, so two lightings are used: its default
# light kit with tone mapping (shows shape and relief) and image-based
# lighting from a plain sky gradient made here (shows the textures' colours).
# The PNGs are requantized to 256 colours to keep each under ~300 KB.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
build="${GDL_BUILD_DIR:-build}"
gdl2gltf="$build/converters/gdl2gltf"
out="docs/images"
for tool in f3d xvfb-run python3; do
  command -v "$tool" >/dev/null || { echo "render-docs: $tool not found (run tools/setup-deps.sh)" >&2; exit 1; }
done
[ -x "$gdl2gltf" ] || { echo "render-docs: $gdl2gltf not built (set GDL_BUILD_DIR)" >&2; exit 1; }
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
libs=(--library="models/aquarobot/materials.gdl" --library="models/aquarobot/textures.gdl")

# --- helpers (Python, standard library only) --------------------------------
cat >"$tmp/sky.py" <<'EOF'
"""A 512x256 equirectangular sky for f3d's image-based lighting: a light
blue-grey sky over a darker grey-blue ground (the background, seen looking
down)."""
import math, struct, sys, zlib
W, H = 512, 256
rows = []
for j in range(H):
    el = math.pi / 2 - math.pi * (j + 0.5) / H
    s = math.sin(el)
    c = (0.50 + 0.15 * s, 0.56 + 0.14 * s, 0.62 + 0.12 * s) if el > 0 else (0.36, 0.40, 0.45)
    rows.append(b"\0" + bytes(int(255 * v) for v in c) * W)
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))
EOF

cat >"$tmp/merge_glb.py" <<'EOF'
"""merge_glb.py OUT.glb IN.glb...: one scene holding every input's root
nodes, for f3d 1.3, which shows one file at a time. Handles what gdl2gltf
writes: one embedded buffer per file, embedded images, textured materials."""
import json, struct, sys

def read_glb(path):
    data = open(path, "rb").read()
    assert struct.unpack_from("<I", data, 0)[0] == 0x46546C67, path + ": not a .glb"
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + jlen])
    blen = struct.unpack_from("<I", data, 20 + jlen)[0]
    return doc, data[28 + jlen:28 + jlen + blen]

def shift_textures(obj, base):  # every textureInfo's "index", extensions included
    if isinstance(obj, dict):
        for k, v in obj.items():
            if k.endswith("Texture") and isinstance(v, dict) and "index" in v:
                v["index"] += base
            shift_textures(v, base)
    elif isinstance(obj, list):
        for v in obj:
            shift_textures(v, base)

keys = ["nodes", "meshes", "materials", "textures", "samplers", "images", "accessors", "bufferViews"]
doc = {"asset": {"version": "2.0", "generator": "tools/render-docs.sh"}, "scene": 0,
       "scenes": [{"name": "merged", "nodes": []}]}
doc.update({k: [] for k in keys})
used, blob = set(), bytearray()
for path in sys.argv[2:]:
    d, b = read_glb(path)
    base = {k: len(doc[k]) for k in keys}
    offset = len(blob)
    blob += b + b"\0" * (-len(b) % 4)
    used.update(d.get("extensionsUsed", []))
    for bv in d.get("bufferViews", []):
        bv["buffer"], bv["byteOffset"] = 0, bv.get("byteOffset", 0) + offset
    for x in d.get("accessors", []) + d.get("images", []):
        if "bufferView" in x:
            x["bufferView"] += base["bufferViews"]
    for t in d.get("textures", []):
        if "sampler" in t:
            t["sampler"] += base["samplers"]
        if "source" in t:
            t["source"] += base["images"]
    shift_textures(d.get("materials", []), base["textures"])
    for mesh in d.get("meshes", []):
        for p in mesh["primitives"]:
            p["attributes"] = {k: v + base["accessors"] for k, v in p["attributes"].items()}
            for k, kind in (("indices", "accessors"), ("material", "materials")):
                if k in p:
                    p[k] += base[kind]
    for n in d.get("nodes", []):
        if "mesh" in n:
            n["mesh"] += base["meshes"]
        if "children" in n:
            n["children"] = [c + base["nodes"] for c in n["children"]]
    for k in keys:
        doc[k] += d.get(k, [])
    doc["scenes"][0]["nodes"] += [n + base["nodes"] for n in d["scenes"][d.get("scene", 0)]["nodes"]]
for k in keys:
    if not doc[k]:
        del doc[k]
if used:
    doc["extensionsUsed"] = sorted(used)
doc["buffers"] = [{"byteLength": len(blob)}]
j = json.dumps(doc, separators=(",", ":")).encode()
j += b" " * (-len(j) % 4)
with open(sys.argv[1], "wb") as f:
    f.write(struct.pack("<III", 0x46546C67, 2, 28 + len(j) + len(blob)))
    f.write(struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))
EOF

cat >"$tmp/quantize.py" <<'EOF'
"""quantize.py IN.png OUT.png: an 8-bit RGB(A) PNG as a 256-colour paletted
one (median cut, no dithering), zlib level 9."""
import struct, sys, zlib

def read_png(path):
    d = open(path, "rb").read()
    i, idat = 8, b""
    while i < len(d):
        n, = struct.unpack(">I", d[i:i + 4])
        t, c = d[i + 4:i + 8], d[i + 8:i + 8 + n]
        if t == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", c)
        elif t == b"IDAT":
            idat += c
        i += 12 + n
    assert depth == 8 and ctype in (2, 6) and interlace == 0, path + ": unexpected PNG layout"
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), w * bpp
    px, prev, p = [], bytearray(stride), 0
    for _ in range(h):
        f, line = raw[p], bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        px += [(line[x] & ~3, line[x + 1] & ~3, line[x + 2] & ~3) for x in range(0, stride, bpp)]
        prev = line
    return w, h, px

def median_cut(hist, n):
    spread = lambda box, ch: max(k[ch] for k, _ in box) - min(k[ch] for k, _ in box)
    boxes = [list(hist.items())]
    while len(boxes) < n:
        boxes.sort(key=lambda b: -sum(c for _, c in b) * max(spread(b, ch) for ch in range(3)))
        box = boxes.pop(0)
        if len(box) < 2:
            boxes.append(box)
            break
        ch = max(range(3), key=lambda ch: spread(box, ch))
        box.sort(key=lambda kc: kc[0][ch])
        total, acc, cut = sum(c for _, c in box), 0, 1
        for i, (_, c) in enumerate(box):
            acc += c
            if acc >= total / 2:
                cut = max(1, min(len(box) - 1, i + 1))
                break
        boxes += [box[:cut], box[cut:]]
    return [tuple(round(sum(k[ch] * c for k, c in b) / sum(c for _, c in b)) for ch in range(3)) for b in boxes]

w, h, px = read_png(sys.argv[1])
hist = {}
for q in px:
    hist[q] = hist.get(q, 0) + 1
pal = median_cut(hist, 256)
index = {q: min(range(len(pal)), key=lambda i: sum((pal[i][ch] - q[ch]) ** 2 for ch in range(3))) for q in hist}
rows = b"".join(b"\0" + bytes(index[q] for q in px[y * w:(y + 1) * w]) for y in range(h))
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
open(sys.argv[2], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 3, 0, 0, 0))
                              + chunk(b"PLTE", b"".join(bytes(c) for c in pal))
                              + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))
EOF

cat >"$tmp/camera.py" <<'EOF'
"""camera.py DIST AZIMUTH ELEVATION FX FY FZ: the f3d camera position DIST
from the focal point, AZIMUTH degrees about +Y from +Z toward +X, ELEVATION
degrees above the horizontal (GDL/glTF axes, Y up)."""
import math, sys
d, az, el, fx, fy, fz = map(float, sys.argv[1:7])
az, el = math.radians(az), math.radians(el)
print("%.2f,%.2f,%.2f" % (fx + d * math.cos(el) * math.sin(az), fy + d * math.sin(el), fz + d * math.cos(el) * math.cos(az)))
EOF

python3 "$tmp/sky.py" "$tmp/sky.png"

# --- models to render ----------------------------------------------------------
to_glb() {  # to_glb INPUT OUTPUT.glb [gdl2gltf options]
  local input="$1" output="$2"
  shift 2
  "$gdl2gltf" --quiet "$input" "$@" -o "$output"
}
root="$here/models"
to_glb models/aquarobot/aquarobot.assembly "$tmp/robot.glb"
to_glb models/terrain/test_floor.gdl "$tmp/floor.glb" "${libs[@]}"
to_glb models/terrain/pond.gdl "$tmp/pond.glb" "${libs[@]}"
to_glb models/terrain/world.gdl "$tmp/world.glb" "${libs[@]}"
python3 "$tmp/merge_glb.py" "$tmp/robot_world.glb" "$tmp/world.glb" "$tmp/robot.glb"

# The whole world with heights exaggerated five times (for the relief only).
cat >"$tmp/relief.gdl" <<EOF
// models/terrain/world.gdl with every height scaled by 5, for a picture
pushmatrix
  scale 1 5 1
  loadunit "$root/terrain/world.gdl"
popmatrix
EOF
to_glb "$tmp/relief.gdl" "$tmp/relief.glb" "${libs[@]}"

# The pond's bottom without its water (a copy of pond.gdl minus the water
# unit), heights 5x: the bowl the water hides.
grep -v 'loadunit "pond_water.gdl"' models/terrain/pond.gdl >"$tmp/pond_bottom_unit.gdl"
cat >"$tmp/pond_bottom.gdl" <<EOF
// models/terrain/pond.gdl without its water unit, every height scaled by 5
pushmatrix
  scale 1 5 1
  loadunit "$tmp/pond_bottom_unit.gdl"
popmatrix
EOF
to_glb "$tmp/pond_bottom.gdl" "$tmp/pond_bottom.glb" "${libs[@]}"

# The south cell's rocks with a foot pad (22.5 cm radius) laid among them for
# scale, as the thesis' Figure 11 shows one; its frame is Z down.
cat >"$tmp/rocks.gdl" <<EOF
// test_floor.gdl and one foot pad, sole on the floor, among the rocks
loadunit "$root/terrain/test_floor.gdl"
pushmatrix
  rotate 90 x
  translate 40 3 -600
  loadunit "$root/aquarobot/foot_pad.gdl"
popmatrix
EOF
to_glb "$tmp/rocks.gdl" "$tmp/rocks.glb" "${libs[@]}"

# The four level-of-detail pairs, high detail on the top row, medium below:
# torso, shoulder link, upper leg, lower leg. The torso's and the shoulder's
# frames are Z down (robotics), so they are turned upright.
cat >"$tmp/lods.gdl" <<EOF
// LOD pairs side by side: row y = 120 high detail, row y = 0 medium
pushmatrix  rotate 90 x  translate -150 132 0  loadunit "$root/aquarobot/torso_lodh.gdl"  popmatrix
pushmatrix  rotate 90 x  translate -150 12 0   loadunit "$root/aquarobot/torso_lodm.gdl"  popmatrix
pushmatrix  rotate 90 x  translate -85 160 0   loadunit "$root/aquarobot/shoulder_link_lodh.gdl"  popmatrix
pushmatrix  rotate 90 x  translate -85 40 0    loadunit "$root/aquarobot/shoulder_link_lodm.gdl"  popmatrix
pushmatrix  translate -40 160 0  loadunit "$root/aquarobot/upper_leg_lodh.gdl"  popmatrix
pushmatrix  translate -40 40 0   loadunit "$root/aquarobot/upper_leg_lodm.gdl"  popmatrix
pushmatrix  translate 40 160 0   loadunit "$root/aquarobot/lower_leg_lodh.gdl"  popmatrix
pushmatrix  translate 40 40 0    loadunit "$root/aquarobot/lower_leg_lodm.gdl"  popmatrix
EOF
to_glb "$tmp/lods.gdl" "$tmp/lods.glb" "${libs[@]}"

# --- rendering -------------------------------------------------------------------
# render NAME LIGHT DIST AZIMUTH ELEVATION FX FY FZ MODEL.glb [f3d options]
#   LIGHT: kit (f3d's lights, tone mapped) or sky (image-based, the sky above)
render() {
  local name="$1" light="$2" pos focal="$6,$7,$8" model="$9"
  pos="$(python3 "$tmp/camera.py" "$3" "$4" "$5" "$6" "$7" "$8")"
  shift 9
  local lighting=(--tone-mapping --bg-color=0.62,0.7,0.78)
  [ "$light" = sky ] && lighting=(--hdri="$tmp/sky.png" --blur-background)
  xvfb-run -a -s "-screen 0 1280x720x24" \
    f3d --dry-run --quiet --resolution=1280,720 --fxaa "${lighting[@]}" \
    --camera-position="$pos" --camera-focal-point="$focal" --camera-view-up=0,1,0 \
    "$@" --output="$tmp/$name.png" "$model"
  python3 "$tmp/quantize.py" "$tmp/$name.png" "$out/$name.png"
  echo "render-docs: $out/$name.png ($(wc -c <"$out/$name.png") bytes)"
}

# The assembled robot in its rest posture, a 3/4 view from above (thesis
# Figure 6), over f3d's grid in the floor plane y = 0 (red: +X, blue: +Z).
render aquarobot          kit 600 35 28    0 75 0      "$tmp/robot.glb" --grid
# The LOD pairs with their triangle edges.
render lod_pairs          kit 500 0 8      -23 101 0   "$tmp/lods.glb" --edges
# The test floor at true scale from the south-west, and its relief 5x.
render test_floor         sky 2500 200 42  0 0 -60     "$tmp/floor.glb"
render test_floor_relief  kit 2500 200 40  0 0 -50     "$tmp/relief.glb"
# Close-ups at true scale: the west steps, the south rocks with a foot pad.
render test_floor_steps   sky 580 119 26   -650 0 0    "$tmp/floor.glb"
render test_floor_rocks   sky 420 0 32     40 0 -640   "$tmp/rocks.glb"
# The pond: the water surface over the mud (f3d 1.3.1 draws the water,
# alpha 0.55 with glTF's BLEND mode, opaque); then its bottom alone, heights 5x.
render pond               sky 800 200 40   600 -5 620  "$tmp/pond.glb" --depth-peeling
render pond_bottom        kit 800 200 35   600 -20 620 "$tmp/pond_bottom.glb"
# The robot on the test floor's start pad, the steps behind it.
render robot_on_floor     sky 800 135 22   -80 40 -80  "$tmp/robot_world.glb" --depth-peeling
