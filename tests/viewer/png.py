"""Decoding of the 8-bit RGB and RGBA, non-interlaced PNG files a browser's screenshot is (stdlib only), and
the robot's blue in them."""

import struct
import zlib


def decode_png(data):
    """(width, height, pixels): pixels[y][x] = (r, g, b)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    at, idat = 8, b""
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError(f"PNG of bit depth {depth}, colour type {colour}, interlace {interlace}: "
                                 "expected 8-bit RGB or RGBA, not interlaced")
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    pixels = []
    for y in range(height):
        start = y * (stride + 1)
        line = bytearray(raw[start + 1:start + 1 + stride])
        unfilter(raw[start], line, previous, channels)
        pixels.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, pixels


def robot_blue(rgb):
    """Whether a pixel is of the robot's blue (its links are drawn #4059a6, shaded): blue well above red."""
    return rgb[2] > rgb[0] + 40


def unfilter(kind, line, previous, bpp):
    """Undoes a PNG scanline filter in place (filter types 0-4 of the PNG specification)."""
    for i in range(len(line)):
        left = line[i - bpp] if i >= bpp else 0
        up = previous[i]
        if kind == 1:
            line[i] = (line[i] + left) & 0xFF
        elif kind == 2:
            line[i] = (line[i] + up) & 0xFF
        elif kind == 3:
            line[i] = (line[i] + (left + up) // 2) & 0xFF
        elif kind == 4:
            corner = previous[i - bpp] if i >= bpp else 0
            p = left + up - corner
            pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
            line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 0xFF
