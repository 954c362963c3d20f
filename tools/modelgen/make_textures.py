#!/usr/bin/env python3
"""Writes the terrain's textures as SGI .rgb images into models/textures/.

    python3 tools/modelgen/make_textures.py [REPO_ROOT]

SGI's image format is IRIS GL's native one (the 1994 models' textures were
.rgb files): a 512-byte big-endian header, then the channels one after the
other, each as rows from the bottom up. sand and rock are written verbatim,
water run-length encoded (storage 1), so readers meet both layouts. The noise
is periodic, so every texture tiles under `wrap repeat`.
"""
import math
import os
import random
import struct
import sys


def value_noise(size, cells, rng):
    """Periodic value noise in [0, 1]: a cells x cells lattice, smoothstepped."""
    lattice = [[rng.random() for _ in range(cells)] for _ in range(cells)]
    out = []
    for y in range(size):
        fy = y * cells / size
        y0, ty = int(fy), fy - int(fy)
        sy = ty * ty * (3 - 2 * ty)
        row = []
        for x in range(size):
            fx = x * cells / size
            x0, tx = int(fx), fx - int(fx)
            sx = tx * tx * (3 - 2 * tx)
            a, b = lattice[y0 % cells][x0 % cells], lattice[y0 % cells][(x0 + 1) % cells]
            c, d = lattice[(y0 + 1) % cells][x0 % cells], lattice[(y0 + 1) % cells][(x0 + 1) % cells]
            row.append((a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy)
        out.append(row)
    return out


def fractal(size, rng, octaves=((4, 0.5), (8, 0.25), (16, 0.15), (32, 0.1))):
    layers = [(value_noise(size, c, rng), w) for c, w in octaves]
    total = sum(w for _, w in layers)
    return [[sum(l[y][x] * w for l, w in layers) / total for x in range(size)] for y in range(size)]


def clamp8(v):
    return max(0, min(255, int(round(v))))


def sand(size=128):
    rng = random.Random(1994)
    n = fractal(size, rng)
    grain = [[rng.random() for _ in range(size)] for _ in range(size)]
    px = []
    for y in range(size):
        for x in range(size):
            v = 0.75 + 0.35 * (n[y][x] - 0.5) + 0.12 * (grain[y][x] - 0.5)
            px.append((clamp8(222 * v), clamp8(196 * v), clamp8(146 * v)))
    return size, size, px


def rock(size=128):
    rng = random.Random(20)
    n = fractal(size, rng, ((4, 0.4), (8, 0.3), (16, 0.2), (64, 0.1)))
    veins = value_noise(size, 8, rng)
    px = []
    for y in range(size):
        for x in range(size):
            crack = 1.0 - 0.45 * max(0.0, 1.0 - abs(veins[y][x] - 0.5) * 25)
            v = (0.55 + 0.6 * (n[y][x] - 0.5)) * crack
            px.append((clamp8(150 * v + 20), clamp8(145 * v + 18), clamp8(138 * v + 16)))
    return size, size, px


def water(size=64):
    px = []
    for y in range(size):
        for x in range(size):
            a = 2 * math.pi * x / size
            b = 2 * math.pi * y / size
            v = 0.5 + 0.25 * math.sin(a + 2 * math.sin(b)) + 0.25 * math.sin(2 * b + math.cos(a))
            q = round(v * 8) / 8  # banded, like the era's dithered water, and it runs well
            px.append((clamp8(40 + 60 * q), clamp8(90 + 80 * q), clamp8(130 + 90 * q)))
    return size, size, px


def header(w, h, z, storage, name):
    return (struct.pack(">hbbHHHHii4s80si", 474, storage, 1, 3, w, h, z, 0, 255, b"\0" * 4,
                        name.encode()[:79].ljust(80, b"\0"), 0) + b"\0" * 404)


def rle_row(row):
    out = bytearray()
    i = 0
    while i < len(row):
        j = i
        while j < len(row) and j - i < 127 and row[j] == row[i]:
            j += 1
        if j - i >= 3:
            out += bytes((j - i, row[i]))
            i = j
            continue
        j = i  # literal run until the next run of three
        while j < len(row) and j - i < 127 and not (j + 2 < len(row) and row[j] == row[j + 1] == row[j + 2]):
            j += 1
        out += bytes((0x80 | (j - i),)) + bytes(row[i:j])
        i = j
    return bytes(out + b"\0")


def write_sgi(path, image, rle, name):
    w, h, px = image
    # Rows are listed bottom first; px holds rows from y = 0 upward, the
    # same order, so t = 0 is the image's bottom as IRIS GL's texgen expects.
    channels = [[[px[y * w + x][c] for x in range(w)] for y in range(h)] for c in range(3)]
    data = bytearray(header(w, h, 3, 1 if rle else 0, name))
    if not rle:
        for ch in channels:
            for row in ch:
                data += bytes(row)
    else:
        rows = [rle_row(row) for ch in channels for row in ch]
        offset = len(data) + 8 * len(rows)
        starts, lengths = [], []
        for r in rows:
            starts.append(offset)
            lengths.append(len(r))
            offset += len(r)
        data += struct.pack(">%dI" % len(rows), *starts) + struct.pack(">%dI" % len(rows), *lengths)
        for r in rows:
            data += r
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)
    return len(data)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    out = os.path.join(root, "models", "textures")
    os.makedirs(out, exist_ok=True)
    for name, make, rle in (("sand", sand, False), ("rock", rock, False), ("water", water, True)):
        n = write_sgi(os.path.join(out, name + ".rgb"), make(), rle, name)
        print("%s.rgb: %d bytes" % (name, n))


if __name__ == "__main__":
    main()
