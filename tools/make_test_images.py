#!/usr/bin/env python3
"""Writes the small test images of tests/images/ (used by the image_map golden cases).

PNG files are written here byte by byte (so that their gamma chunks and palettes are exactly as
intended); JPEG, TGA and GIF are converted from the PPM with ImageMagick's `convert`.

    tools/make_test_images.py
"""
import os
import struct
import subprocess
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "images")
W, H = 8, 6


def pixel(x, y):
    """An asymmetric picture: red grows to the right, green grows downwards, a blue mark at the
    top-left corner, a white column at x = 6 and a black row at the bottom."""
    r = int(255 * x / (W - 1))
    g = int(255 * y / (H - 1))
    b = 255 if (x < 2 and y < 2) else 40
    if x == 6:
        r, g, b = 255, 255, 255
    if y == H - 1:
        r, g, b = 0, 0, 0
    return r, g, b


def chunk(kind, data):
    c = kind + data
    return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)


def png(name, color_type, depth, rows, extra=b""):
    """rows: list of bytes (without the filter byte)."""
    raw = b"".join(b"\0" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", W, H, depth, color_type, 0, 0, 0)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra
    data += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    px = [[pixel(x, y) for x in range(W)] for y in range(H)]
    # 8-bit RGB, no gamma information (read as sRGB).
    png("rgb8.png", 2, 8, [bytes(c for p in row for c in p) for row in px])
    # The same with a gAMA chunk of 1.0 (linear data).
    png("rgb8_linear.png", 2, 8, [bytes(c for p in row for c in p) for row in px],
        chunk(b"gAMA", struct.pack(">I", 100000)))
    # 16-bit RGB: a smooth ramp that 8 bits cannot hold exactly.
    rows16 = []
    for y in range(H):
        row = b""
        for x in range(W):
            r, g, b = px[y][x]
            row += struct.pack(">HHH", min(65535, r * 257 + 100 * (x % 2)), g * 257, b * 257)
        rows16.append(row)
    png("rgb16.png", 2, 16, rows16)
    # RGBA: the right half half-transparent, the bottom-left corner fully transparent.
    rowsa = []
    for y in range(H):
        row = b""
        for x in range(W):
            a = 128 if x >= W // 2 else 255
            if x < 2 and y >= H - 2:
                a = 0
            row += bytes(px[y][x]) + bytes([a])
        rowsa.append(row)
    png("rgba8.png", 6, 8, rowsa)
    # 8-bit grey: a height field for bump maps (a ridge along x = 3..4, rising to the right).
    grey = [bytes(min(255, 30 * x + (120 if x in (3, 4) else 0)) for x in range(W)) for y in range(H)]
    png("grey8.png", 0, 8, grey)
    # A 4-entry palette image (2 bits per index) with a tRNS entry: index 3 is fully transparent.
    pal = [(200, 30, 30), (30, 200, 30), (30, 30, 200), (250, 250, 250)]
    idx = [[(x // 2 + y // 3) % 4 for x in range(W)] for y in range(H)]
    rows = []
    for y in range(H):
        bits = 0
        row = bytearray()
        for x in range(W):
            bits = (bits << 2) | idx[y][x]
            if x % 4 == 3:
                row.append(bits)
                bits = 0
        rows.append(bytes(row))
    png("palette.png", 3, 2, rows,
        chunk(b"PLTE", b"".join(bytes(c) for c in pal)) + chunk(b"tRNS", bytes([255, 255, 255, 0])))
    # The same palette image as colour-mapped TGA files (24-bit map entries, bottom-up rows), raw
    # (type 1) and run-length encoded (type 9, one run and one literal packet per row).
    cmap = b"".join(bytes((c[2], c[1], c[0])) for c in pal)
    for name, ftype in [("palette.tga", 1), ("palette_rle.tga", 9)]:
        header = struct.pack("<BBBHHBHHHHBB", 0, 1, ftype, 0, len(pal), 24, 0, 0, W, H, 8, 0)
        body = b""
        for y in reversed(range(H)):
            row = [idx[y][x] for x in range(W)]
            if ftype == 1:
                body += bytes(row)
            else:
                body += bytes([0x80 | 1, row[0]]) + bytes([W - 3]) + bytes(row[2:])
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(header + cmap + body)
    # Netpbm files (read without gamma adjustment by POV-Ray 3.7).
    with open(os.path.join(OUT, "rgb.ppm"), "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (W, H) + b"".join(bytes(p) for row in px for p in row))
    with open(os.path.join(OUT, "grey.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (W, H) + b"".join(grey))
    ppm = os.path.join(OUT, "rgb.ppm")
    for name, opts in [("rgb.tga", []), ("rgb.gif", []), ("rgb.jpg", ["-quality", "100"])]:
        subprocess.run(["convert", ppm] + opts + [os.path.join(OUT, name)], check=True)


if __name__ == "__main__":
    main()
