#!/usr/bin/env python3
"""Is a screenshot more than a blank window?  Standard library only (zlib).

  png_stats.py SHOT.png [--min-colours 50] [--min-coverage 0.01]

Decodes an 8-bit, non-interlaced PNG (greyscale, RGB, palette, with or without
alpha; what f3d writes), counts its distinct colours and the share of pixels
that differ from the background (the colour of the top-left corner). Prints
one line "width=W height=H colours=N coverage=F"; exits 1 if there are fewer
than --min-colours colours or less than --min-coverage of the image is covered,
2 if the file is not a PNG it can read.
"""
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, plte = 8, [], None
    width = height = depth = ctype = interlace = None
    while pos < len(data):
        length, kind = struct.unpack_from(">I4s", data, pos)
        body = data[pos + 8:pos + 8 + length]
        if zlib.crc32(data[pos + 4:pos + 8 + length]) != struct.unpack_from(">I", data, pos + 8 + length)[0]:
            raise ValueError(f"bad CRC in {kind!r}")
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            plte = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if width is None or depth != 8 or interlace:
        raise ValueError("only 8-bit non-interlaced PNGs are handled")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        off = y * (stride + 1)
        ftype, line = raw[off], bytearray(raw[off + 1:off + 1 + stride])
        bpp = channels
        if ftype == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif ftype == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif ftype == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ftype == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        elif ftype != 0:
            raise ValueError(f"bad filter type {ftype}")
        rows.append(bytes(line))
        prev = line
    pixels = []
    for line in rows:
        if ctype == 3:
            pixels.extend(plte[3 * v:3 * v + 3] for v in line)
        else:
            pixels.extend(line[i:i + channels] for i in range(0, stride, channels))
    return width, height, pixels


def main():
    args = sys.argv[1:]
    opts = {"--min-colours": 50.0, "--min-coverage": 0.01}
    for k in list(opts):
        if k in args:
            i = args.index(k)
            opts[k] = float(args[i + 1])
            del args[i:i + 2]
    if len(args) != 1:
        raise SystemExit(__doc__)
    try:
        width, height, pixels = decode(args[0])
    except (OSError, ValueError, KeyError, struct.error, zlib.error) as e:
        print(f"{args[0]}: {e}")
        return 2
    colours = len(set(pixels))
    background = pixels[0]
    coverage = sum(1 for p in pixels if p != background) / len(pixels)
    print(f"width={width} height={height} colours={colours} coverage={coverage:.3f}")
    if colours < opts["--min-colours"] or coverage < opts["--min-coverage"]:
        print(f"{args[0]}: nearly uniform (needs >= {opts['--min-colours']:.0f} colours "
              f"and >= {opts['--min-coverage']:.0%} of the image off the background)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
