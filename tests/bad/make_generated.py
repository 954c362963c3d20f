#!/usr/bin/env python3
"""Writes the generated inputs of the bad-input corpus (tests/bad/): binary
garbage, wrong encodings and a file of one very long line. Deterministic, so
running it again changes nothing; the outputs are committed beside it."""
import os

here = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)


# 4 KiB from a fixed linear congruential generator: every byte value, NULs
# included, no text structure.
state, out = 12345, bytearray()
for _ in range(4096):
    state = (state * 1103515245 + 12345) & 0x7FFFFFFF
    out.append((state >> 16) & 0xFF)
write("binary_garbage.gdl", bytes(out))

# Latin-1 (not UTF-8): fine inside a comment, an error inside a name.
write("non_utf8_name.gdl", "// modèle d'un café\ndefmaterial café diffuse 1 1 1 defend\n".encode("latin-1"))
# A Latin-1 no-break space (0xA0) glued to a number.
write("non_utf8_in_number.gdl", b"translate 1\xa0 0 0\n")
# A UTF-8 byte-order mark before the first command.
write("utf8_bom.gdl", b"\xef\xbb\xbfpolygon 3 0 0 0 1 0 0 0 1 0\n")
# The whole file in UTF-16 (little-endian, with its BOM).
write("utf16.gdl", "polygon 3 0 0 0 1 0 0 0 1 0\n".encode("utf-16"))
# A NUL byte between two commands.
write("nul_byte.gdl", b"polygon 3 0 0 0 1 0 0 0 1 0\n\x00\npolygon 3 0 0 0 1 0 0 0 1 0\n")
# CRLF line endings are white space; the error's line must still be right
# (the unknown command is on line 4).
write("crlf_error_line_4.gdl", b"setcolor 1 0 0\r\npolygon 3 0 0 0\r\n 1 0 0 0 1 0\r\nsetcolour 1 1 1\r\n")

# One line of about 100 KB: a polygon of 8000 vertices whose last number is
# a word. The diagnostic's column is past 100000; its quoted line is a window.
verts = " ".join(f"{i % 97}.5 {i % 89}.25 0" for i in range(7999))
write("long_line.gdl", f"polygon 8000 {verts} 1 1 oops\n".encode())

# Units nested deeper than the session's limit (LoadOptions::max_include_depth,
# 32 levels counting the file given to load): a chain of 32 units, each
# including the next; the 32nd is one too many.
deep = os.path.join(here, "units", "deep")
os.makedirs(deep, exist_ok=True)
write("include_too_deep.gdl", b'loadunit "units/deep/01.gdl"\n')
for i in range(1, 33):
    body = b"polygon 3 0 0 0 1 0 0 0 1 0\n"
    if i < 32:
        body += f'loadunit "{i + 1:02d}.gdl"\n'.encode()
    write(os.path.join("units", "deep", f"{i:02d}.gdl"), body)

# A file name with a NUL byte in it: no file can have it (the system would
# see only "units/broken.gdl"), so the unit is not found.
write("nul_in_file_name.gdl", b'loadunit "units/broken.gdl\x00.gdl"\n')

# Images whose headers ask for more pixels than a texture may have (16384 per
# side, 8192 x 8192 in all); the plugins would allocate it all before decoding.
# (images/huge.jpg, 26640 x 32784, is the fuzz_image input that found it:
# fuzz/regressions/image/jpeg-size-int-overflow.jpg.)
import struct
import zlib


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


write(os.path.join("images", "huge.png"),
      b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0))
      + png_chunk(b"IDAT", zlib.compress(b"\x00\x00\x00\x00")) + png_chunk(b"IEND", b""))
# An SGI image, run-length encoded, one row of 20000 grey pixels (runs of 127).
runs = b""
left = 20000
while left:
    n = min(127, left)
    runs += bytes([n, 0x80])
    left -= n
runs += b"\x00"
header = struct.pack(">hBBHHHH", 474, 1, 1, 1, 20000, 1, 1).ljust(512, b"\x00")
write(os.path.join("images", "wide.rgb"), header + struct.pack(">II", 520, len(runs)) + runs)
