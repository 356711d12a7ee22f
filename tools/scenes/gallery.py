"""gallery: the material model's showcase, with textures of its own: a brick
wall with a normal map under a raking lamp, a wooden floor whose roughness
comes from a metallic-roughness texture, and a glowing sign whose emissive
texture lights the room (its black texels emit nothing)."""

import math

from .gltf import EMISSIVE_STRENGTH, SPECULAR, camera, diffuse, document, dot, look_at, material, png_rgb, sub
from .mesh import Mesh, box, quad, room_faces

SIZE = 128  # texels per texture side
ROOM = ((-2.5, 0.0, -2.0), (2.5, 3.0, 2.0))
EYE, TARGET = (0.3, 1.45, 1.85), (-0.1, 1.25, -2.0)


def frac(x):
    return x - math.floor(x)


def hash01(*ints):
    """A deterministic pseudo-random number in [0, 1) from integers."""
    h = 2166136261
    for i in ints:
        h = ((h ^ (i & 0xFFFFFFFF)) * 16777619) & 0xFFFFFFFF
    h ^= h >> 13
    h = (h * 0x5bd1e995) & 0xFFFFFFFF
    return (h ^ (h >> 15)) / 4294967296.0


# Bricks: 4 courses per texture, 2 bricks per course, every other course
# shifted by half a brick; mortar joints 0.04 wide (in UV), bevelled.
def brick_cell(u, v):
    row = int(math.floor(v * 4.0))
    x = u * 2.0 + (0.5 if row % 2 else 0.0)
    col = int(math.floor(x))
    return row, col % 2, frac(x), frac(v * 4.0)


def brick_height(u, v):
    _, _, fx, fy = brick_cell(u, v)
    d = min(fx * 0.5, (1.0 - fx) * 0.5, fy * 0.25, (1.0 - fy) * 0.25)  # distance to a joint, in UV
    return max(0.0, min(1.0, (d - 0.02) / 0.015))


def brick_color(x, y):
    u, v = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    if brick_height(u, v) <= 0.0:
        return (170, 165, 155)  # mortar
    row, col, _, _ = brick_cell(u, v)
    t = hash01(row, col)
    speck = hash01(x, y, 7) * 18.0
    return (150 + 50 * t + speck, 60 + 25 * t + speck * 0.5, 45 + 15 * t + speck * 0.4)


def brick_normal(x, y):
    """Tangent-space normal from the height field (+x along u, +y along v,
    as the renderer's tangent frame: bitangent = w cross(n, t) = dP/dv)."""
    e = 1.0 / SIZE
    u, v = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    du = (brick_height(u + e, v) - brick_height(u - e, v)) / (2 * e)
    dv = (brick_height(u, v + e) - brick_height(u, v - e)) / (2 * e)
    s = 0.012  # relief depth, in UV units
    n = (-du * s, -dv * s, 1.0)
    ln = math.sqrt(dot(n, n))
    return tuple(255.0 * (0.5 + 0.5 * c / ln) for c in n)


# Floor planks along u: 6 per texture, grain along them.
def plank_color(x, y):
    u, v = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    p = int(v * 6.0)
    t = hash01(p, 11)
    grain = 0.5 + 0.5 * math.sin(40.0 * v + 6.0 * math.sin(9.0 * u + 3.0 * t) + 10.0 * t)
    edge = 0.6 if frac(v * 6.0) < 0.03 else 1.0
    return tuple(c * edge for c in (120 + 40 * t + 25 * grain, 78 + 25 * t + 15 * grain, 45 + 15 * t + 8 * grain))


def plank_metal_rough(x, y):
    """G: roughness (worn planks rougher), B: metallic 0."""
    u, v = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    t = hash01(int(v * 6.0), 23)
    grain = 0.5 + 0.5 * math.sin(55.0 * v + 5.0 * math.sin(7.0 * u))
    return (0, 255 * (0.25 + 0.4 * t + 0.15 * grain), 0)


# The sign: "VSL" in a 5 x 7 pixel font, warm white on black, on a texture
# twice as wide as it is tall in the sign's UVs.
GLYPHS = {
    "V": ["1...1", "1...1", "1...1", "1...1", ".1.1.", ".1.1.", "..1.."],
    "S": [".1111", "1....", "1....", ".111.", "....1", "....1", "1111."],
    "L": ["1....", "1....", "1....", "1....", "1....", "1....", "11111"],
}


def sign_color(x, y):
    u, v = (x + 0.5) / SIZE, (y + 0.5) / SIZE
    cols, rows = 23, 11  # 3 glyphs of 5 + 2 gaps of 2 + margins of 2
    cx, cy = int(u * cols) - 2, int(v * rows) - 2
    if 0 <= cy < 7 and 0 <= cx < 19:
        g, gx = divmod(cx, 7)
        if gx < 5 and GLYPHS["VSL"[g]][cy][gx] == "1":
            return (255, 190, 120)
    return (0, 0, 0)


def scene():
    images = [("bricks", png_rgb(SIZE, SIZE, brick_color)), ("bricks_normal", png_rgb(SIZE, SIZE, brick_normal)),
              ("planks", png_rgb(SIZE, SIZE, plank_color)), ("planks_mr", png_rgb(SIZE, SIZE, plank_metal_rough)),
              ("sign", png_rgb(SIZE, SIZE, sign_color))]
    no_spec = {SPECULAR: {"specularFactor": 0.0}}
    bricks = material("bricks", (1.0, 1.0, 1.0), 0, 0.85)
    bricks["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    bricks["normalTexture"] = {"index": 1, "scale": 1.0}
    planks = material("planks", (1.0, 1.0, 1.0), 1, 1)
    planks["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 2}
    planks["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {"index": 3}
    sign = material("sign", (0.02, 0.02, 0.02), 0, 0.6, emissive=(1.0, 1.0, 1.0),
                    extensions={EMISSIVE_STRENGTH: {"emissiveStrength": 12.0}})
    sign["emissiveTexture"] = {"index": 4}
    lamp = material("lamp", (0.0, 0.0, 0.0), 0, 1, emissive=(1.0, 0.95, 0.85),
                    extensions={EMISSIVE_STRENGTH: {"emissiveStrength": 20.0}} | no_spec)
    materials = [diffuse("plaster", (0.72, 0.7, 0.66)), diffuse("ceiling", (0.8, 0.8, 0.8)), bricks, planks, sign,
                 lamp, material("steel", (0.8, 0.8, 0.82), 1, 0.25)]

    meshes = []
    lo, hi = ROOM
    mid = tuple((a + b) / 2 for a, b in zip(lo, hi))
    width = hi[0] - lo[0]
    for name, corners in room_faces(lo, hi).items():
        mat = {"back_wall": "bricks", "floor": "planks", "ceiling": "ceiling"}.get(name, "plaster")
        m = Mesh(name, mat, has_uv=mat in ("bricks", "planks"))
        quad(m, corners, uv_scale=1.0 / 1.2 if mat == "bricks" else 1.0)
        meshes.append(m.check_faces(lambda n, c: dot(n, sub(mid, c)) > 0.0))
    # The sign, 1 cm in front of the bricks, its texture spanning it once.
    z = lo[2] + 0.01
    s = Mesh("sign", "sign", has_uv=True)
    corners = [(-0.8, 1.7, z), (0.8, 1.7, z), (0.8, 2.4, z), (-0.8, 2.4, z)]
    quad(s, corners, uv_scale=1.0 / 1.6)
    # quad's v runs up from the first edge; the texture's v runs down, and
    # the sign is 1.6 x 0.7: map v to 0..1 from the top.
    s.uvs = [(rnd_uv(p[0] + 0.8, 1.6), rnd_uv(2.4 - p[1], 0.7)) for p in s.positions]
    meshes.append(s.check_faces(lambda n, c: n[2] > 0.0))
    # A lamp near the ceiling, close to the wall, facing down: it rakes the bricks.
    lamp_mesh = Mesh("lamp", "lamp")
    y = hi[1] - 0.02
    quad(lamp_mesh, [(-1.2, y, lo[2] + 0.15), (1.2, y, lo[2] + 0.15), (1.2, y, lo[2] + 0.35), (-1.2, y, lo[2] + 0.35)])
    meshes.append(lamp_mesh.check_faces(lambda n, c: n[1] < 0.0))
    meshes.append(box(Mesh("bench", "steel"), (-1.6, 0.0, -1.2), (-0.4, 0.45, -0.8)))
    return document("gallery", meshes, materials, [camera(EYE, math.radians(55.0), look_at(EYE, TARGET))],
                    extras={"description": __doc__.split("\n")[0]}, images=images)


def rnd_uv(offset, length):
    return round(offset / length, 6) + 0.0
