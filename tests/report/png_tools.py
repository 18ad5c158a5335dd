#!/usr/bin/env python3
"""Small PNG tools for the report tests, standard library only (zlib): decode an 8-bit, non-interlaced
RGB/RGBA/grey PNG (what Chromium's --screenshot writes), measure how much of it is not background, and
crop a band of rows into a new PNG (to look at a long screenshot piece by piece).

  png_tools.py stats FILE              -> prints "width height nonwhite_fraction distinct_colours"
  png_tools.py crop FILE OUT Y0 Y1     -> rows [Y0, Y1) of FILE into OUT
"""
import struct
import sys
import zlib

CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}


def decode(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = ihdr
    if depth != 8 or interlace != 0 or colour not in CHANNELS:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    bpp = CHANNELS[colour]
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def stats(path):
    width, height, bpp, rows = decode(path)
    nonwhite, colours = 0, set()
    for y in range(0, height, 2):
        row = rows[y]
        for x in range(0, width, 2):
            px = row[x * bpp:x * bpp + min(bpp, 3)]
            colours.add(px)
            if min(px) < 235:
                nonwhite += 1
    samples = ((height + 1) // 2) * ((width + 1) // 2)
    return width, height, nonwhite / samples, len(colours)


def crop(path, out, y0, y1):
    width, height, bpp, rows = decode(path)
    y1 = min(y1, height)
    colour = {1: 0, 2: 4, 3: 2, 4: 6}[bpp]
    raw = b"".join(b"\x00" + rows[y] for y in range(y0, y1))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, y1 - y0, 8, colour, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
    open(out, "wb").write(png)


if __name__ == "__main__":
    if sys.argv[1] == "stats":
        print(*stats(sys.argv[2]))
    elif sys.argv[1] == "crop":
        crop(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
    else:
        sys.exit(f"unknown command {sys.argv[1]}")
