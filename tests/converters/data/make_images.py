#!/usr/bin/env python3
"""Writes the small test images in textures/ (run from this directory).

SGI images are written by hand (the format is simple: a 512-byte header and
one plane per channel, bottom row first, optionally run-length encoded), so
the tests do not depend on the library under test to make their inputs.
stripes.jpg (16 x 16: bottom half red, top half green) was written once with
OpenSceneGraph's JPEG plugin (JPEG is too involved to encode here).
"""
import struct
import zlib

RED, GREEN, BLUE, WHITE = (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)


def sgi(path, rows, channels, rle):
    """rows[0] is the BOTTOM row (SGI's and IRIS GL's order)."""
    h, w = len(rows), len(rows[0])
    header = struct.pack('>hbbHHHHii4x80si404x', 474, 1 if rle else 0, 1, 3 if channels > 1 else 2,
                         w, h, channels, 0, 255, b'gdl test', 0)
    assert len(header) == 512
    planes = [[bytes(px[c] for px in row) for row in rows] for c in range(channels)]
    if not rle:
        data = b''.join(b''.join(plane) for plane in planes)
        open(path, 'wb').write(header + data)
        return
    # RLE: offset and length tables (one entry per row per channel), then runs.
    encoded = []
    for plane in planes:
        for row in plane:
            out = bytearray()
            i = 0
            while i < len(row):  # literal runs only: valid and simple
                n = min(127, len(row) - i)
                out.append(0x80 | n)
                out += row[i:i + n]
                i += n
            out.append(0)
            encoded.append(bytes(out))
    table_size = 2 * 4 * len(encoded)
    offsets, lengths, pos = [], [], 512 + table_size
    for e in encoded:
        offsets.append(pos)
        lengths.append(len(e))
        pos += len(e)
    tables = struct.pack('>%dI' % len(encoded), *offsets) + struct.pack('>%dI' % len(encoded), *lengths)
    open(path, 'wb').write(header + tables + b''.join(encoded))


def png(path, rows_top_down, channels):
    color_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    h, w = len(rows_top_down), len(rows_top_down[0])
    raw = b''.join(b'\0' + b''.join(bytes(px) for px in row) for row in rows_top_down)

    def chunk(tag, body):
        return struct.pack('>I', len(body)) + tag + body + struct.pack('>I', zlib.crc32(tag + body))
    data = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, color_type, 0, 0, 0))
            + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
    open(path, 'wb').write(data)
    return data


# 4 x 2: bottom row red, top row green. A flipped reader or writer shows up.
stripes = [[RED] * 4, [GREEN] * 4]
sgi('textures/stripes.rgb', stripes, 3, rle=True)
sgi('textures/stripes_verbatim.sgi', stripes, 3, rle=False)
png('textures/stripes.png', list(reversed(stripes)), 3)
# 4 x 4 RGBA: left half opaque white, right half half-transparent blue.
sgi('textures/glass.rgba', [[WHITE + (255,)] * 2 + [BLUE + (128,)] * 2] * 4, 4, rle=True)
# 2 x 2 luminance: dark bottom, light top.
sgi('textures/gray.bw', [[(40,), (40,)], [(220,), (220,)]], 1, rle=False)
# 8 x 8 checker, the floor of the feature models.
checker = [[WHITE if (x // 2 + y // 2) % 2 else (60, 60, 160) for x in range(8)] for y in range(8)]
sgi('textures/checker.rgb', checker, 3, rle=True)
# 3 x 5: not a power of two (IRIS GL scaled such images to one).
sgi('textures/npot.rgb', [[(50 * y, 80 * x, 100) for x in range(3)] for y in range(5)], 3, rle=False)
# Misnamed: a PNG under an SGI name. Readers must go by content.
png('textures/misnamed.rgb', list(reversed(stripes)), 3)
# Broken inputs.
open('textures/truncated.rgb', 'wb').write(open('textures/stripes.rgb', 'rb').read()[:530])
open('textures/not_an_image.rgb', 'w').write('this is not an image\n')
