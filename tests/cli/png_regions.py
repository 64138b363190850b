#!/usr/bin/env python3
"""Counts pixels of named colours in regions of an 8-bit RGB PNG (the viewer's screenshots).

usage: png_regions.py FILE.png
prints one line per (region, colour): "REGION COLOUR COUNT", and "size W H" first.
Colours are classes of hue, not exact values, since the renderer shades and blends.
"""
import struct
import sys
import zlib


def decode_rgb8(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour != 2 or interlace != 0:
                sys.exit(f"{path}: expected 8-bit RGB, not interlaced")
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * 3
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - 3] if x >= 3 else 0
            b = prev[x]
            c = prev[x - 3] if x >= 3 else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[x] = (line[x] + pred) & 255
        rows.append(line)
        prev = line
    return width, height, rows


COLOURS = {
    # The overlays glow in their own colours (viewer/OverlayScene.h).
    "lidar_hit": lambda r, g, b: r > 200 and g < 70 and b < 70,
    "estimate": lambda r, g, b: r > 200 and 110 < g < 190 and b < 60,
    "truth": lambda r, g, b: g > 180 and r < 90 and b < 90,
    # The robot's blue base, shaded.
    "robot": lambda r, g, b: b > 90 and b > r + 50 and b > g + 35,
    # The map panel: black, white and grey cells.
    "map_free": lambda r, g, b: r == g == b == 235,
    "map_occupied": lambda r, g, b: r == g == b == 0,
}


def main():
    width, height, rows = decode_rgb8(sys.argv[1])
    print(f"size {width} {height}")
    regions = {
        "all": (0, 0, width, height),
        "centre": (width // 2 - 150, height // 2 - 150, width // 2 + 150, height // 2 + 150),
        "panel": (width - 280, height - 280, width, height),
    }
    for name, (x0, y0, x1, y1) in regions.items():
        for colour, test in COLOURS.items():
            n = 0
            for y in range(y0, y1):
                line = rows[y]
                for x in range(x0, x1):
                    if test(line[3 * x], line[3 * x + 1], line[3 * x + 2]):
                        n += 1
            print(f"{name} {colour} {n}")


if __name__ == "__main__":
    main()
