#!/usr/bin/env python3
"""png_check.py FILE: FILE is a PNG whose every chunk's CRC-32 is right and
whose image data inflates to the size its header gives (8-bit RGB rows, one
filter byte each)."""
import struct
import sys
import zlib

data = open(sys.argv[1], "rb").read()
if data[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit(f"{sys.argv[1]}: not a PNG signature")
pos, chunks, idat = 8, [], b""
while pos < len(data):
    (length,) = struct.unpack(">I", data[pos:pos + 4])
    kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
    (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
    if zlib.crc32(kind + body) != crc:
        sys.exit(f"{sys.argv[1]}: chunk {kind.decode()} at byte {pos}: bad CRC")
    chunks.append(kind)
    if kind == b"IHDR":
        width, height = struct.unpack(">II", body[:8])
    if kind == b"IDAT":
        idat += body
    pos += 12 + length
if chunks[0] != b"IHDR" or chunks[-1] != b"IEND":
    sys.exit(f"{sys.argv[1]}: chunks {chunks}: IHDR first and IEND last expected")
raw = zlib.decompress(idat)
if len(raw) != height * (1 + 3 * width):
    sys.exit(f"{sys.argv[1]}: {len(raw)} bytes of rows, {height * (1 + 3 * width)} expected")
print(f"{sys.argv[1]}: {width} x {height}, {len(chunks)} chunks, CRCs right")
