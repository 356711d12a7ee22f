#!/usr/bin/env python3
"""A procedural sun and sky as an equirectangular Radiance .hdr (RGBE),
in vsl's environment orientation (README, Environment light): +Y up, the
image's top row looking up, u = 0.5 + atan2(x, -z) / 2 pi, v = acos(y) / pi.
A blue-to-white sky, a dark ground below the horizon, and a sun of radius
2 degrees at 35 degrees elevation that gives about 3/4 of the horizontal
irradiance. Usage: python3 tools/scenes/sky.py OUT.hdr [WIDTH]"""

import math
import sys

SUN_ELEVATION, SUN_AZIMUTH, SUN_RADIUS = math.radians(35.0), math.radians(-50.0), math.radians(2.0)


def direction(u, v):
    phi, theta = (u - 0.5) * 2.0 * math.pi, v * math.pi
    return (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))


def radiance(d, sun):
    y = d[1]
    if math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(d, sun))))) < SUN_RADIUS:
        return (1000.0, 900.0, 750.0)
    if y < 0.0:
        return (0.02, 0.019, 0.018)
    t = y ** 0.5  # white near the horizon, blue above
    return (0.22 - 0.14 * t, 0.25 - 0.1 * t, 0.28 - 0.01 * t)


def rgbe(c):
    m = max(c)
    if m < 1e-32:
        return bytes(4)
    e = math.frexp(m)[1]
    f = 256.0 / 2.0 ** e
    return bytes([min(255, int(x * f)) for x in c] + [e + 128])


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.split("Usage: ")[1])
    w = int(sys.argv[2]) if len(sys.argv) == 3 else 1024
    h = w // 2
    ce = math.cos(SUN_ELEVATION)
    sun = (ce * math.sin(SUN_AZIMUTH), math.sin(SUN_ELEVATION), -ce * math.cos(SUN_AZIMUTH))
    out = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w))
    for j in range(h):
        for i in range(w):  # flat (not run-length) scanlines, which every reader takes
            out += rgbe(radiance(direction((i + 0.5) / w, (j + 0.5) / h), sun))
    with open(sys.argv[1], "wb") as f:
        f.write(out)
    print(f"wrote {sys.argv[1]}")


if __name__ == "__main__":
    main()
