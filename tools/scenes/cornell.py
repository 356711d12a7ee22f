"""The Cornell box scenes: cornell and cornell-glossy.

The geometry is the published Cornell box data (Cornell University Program of
Computer Graphics), given in millimetres with +y up and the camera looking
along +z. glTF wants metres and a camera looking down -Z, so every point is
scaled by 0.001 and rotated 180 degrees about y: (x, y, z) -> (-x, y, -z).
A rotation, not a mirror, so windings and handedness survive.
"""

import math

from .gltf import (ANISOTROPY, EMISSIVE_STRENGTH, camera, centroid, check, cross, diffuse, document, dot,
                   material, normalize, rnd, sub)

MM = 0.001

# Quads in millimetres, vertices in the published order. Every box quad is
# counter-clockwise seen from inside the box (glTF front faces), which
# Mesh.add_quad checks.
LIGHT = [(343.0, 548.3, 227.0), (343.0, 548.3, 332.0), (213.0, 548.3, 332.0), (213.0, 548.3, 227.0)]
BOX = [  # (name, quad)
    ("floor", [(552.8, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 559.2), (549.6, 0.0, 559.2)]),
    ("ceiling", [(556.0, 548.8, 0.0), (556.0, 548.8, 559.2), (0.0, 548.8, 559.2), (0.0, 548.8, 0.0)]),
    ("back_wall", [(549.6, 0.0, 559.2), (0.0, 0.0, 559.2), (0.0, 548.8, 559.2), (556.0, 548.8, 559.2)]),
    ("right_wall", [(0.0, 0.0, 559.2), (0.0, 0.0, 0.0), (0.0, 548.8, 0.0), (0.0, 548.8, 559.2)]),  # image right
    ("left_wall", [(552.8, 0.0, 0.0), (549.6, 0.0, 559.2), (556.0, 548.8, 559.2), (556.0, 548.8, 0.0)]),
]
# Blocks: top height and the top's corners (x, z) in order; sides drop to y = 0.
SHORT_BLOCK = (165.0, [(130.0, 65.0), (82.0, 225.0), (240.0, 272.0), (290.0, 114.0)])
TALL_BLOCK = (330.0, [(423.0, 247.0), (265.0, 296.0), (314.0, 456.0), (472.0, 406.0)])

CAMERA_MM = (278.0, 273.0, -800.0)
YFOV = 2.0 * math.atan(0.0125 / 0.035)  # 35 mm lens, 25 mm film: 39.31 degrees

WHITE = (0.725, 0.71, 0.68)
RED = (0.63, 0.065, 0.05)
GREEN = (0.14, 0.45, 0.091)
LIGHT_RADIANCE = (17.0, 12.0, 4.0)

SOURCE = {"source": "Cornell box data, Cornell University Program of Computer Graphics"}


def to_gltf(p):
    x, y, z = p
    return (rnd(-x * MM), rnd(y * MM), rnd(-z * MM))


class Mesh:
    """Triangles with their own vertices, so every triangle has its exact
    geometric normal (flat shading; the published left wall is not planar)."""

    def __init__(self, name):
        self.name = name
        self.material = "white"
        self.has_uv = False
        self.positions, self.normals, self.uvs = [], [], []

    @property
    def indices(self):
        return range(len(self.positions))

    def add_quad(self, quad_mm, outward):
        """outward(normal, triangle_centroid) must hold for both triangles."""
        q = [to_gltf(p) for p in quad_mm]
        # Brushing direction for anisotropy: u runs along the first edge.
        t = normalize(sub(q[1], q[0]))
        b = cross(normalize(cross(sub(q[1], q[0]), sub(q[2], q[0]))), t)
        for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
            n = normalize(cross(sub(tri[1], tri[0]), sub(tri[2], tri[0])))  # CCW front face
            check(outward(n, centroid(tri)), f"{self.name}: front face points the wrong way")
            for p in tri:
                self.positions.append(p)
                self.normals.append(tuple(rnd(c) for c in n))
                d = sub(p, q[0])
                self.uvs.append((rnd(dot(d, t)), rnd(dot(d, b))))


def block_mesh(name, block):
    top_y, corners = block
    top = [(x, top_y, z) for x, z in corners]
    bottom = [(x, 0.0, z) for x, z in corners]
    mid = to_gltf(centroid(top + bottom))
    faces = [top]
    for i in range(4):  # each top edge a -> b dropped to the floor
        j = (i + 1) % 4
        faces.append([top[j], top[i], bottom[i], bottom[j]])
    mesh = Mesh(name)
    for face in faces:
        mesh.add_quad(face, lambda n, c: dot(n, sub(c, mid)) > 0.0)
    return mesh


def box_meshes():
    centre = to_gltf(centroid([p for _, quad in BOX for p in quad]))
    light = Mesh("light")
    light.add_quad(LIGHT, lambda n, c: n[1] < -0.999)  # faces straight down
    meshes = [light]
    for name, quad in BOX:
        mesh = Mesh(name)
        mesh.add_quad(quad, lambda n, c: dot(n, sub(centre, c)) > 0.0)
        meshes.append(mesh)
    meshes.append(block_mesh("short_block", SHORT_BLOCK))
    meshes.append(block_mesh("tall_block", TALL_BLOCK))
    return meshes


def light_material():
    peak = max(LIGHT_RADIANCE)
    return material("light", (0.0, 0.0, 0.0), 0, 1, emissive=[c / peak for c in LIGHT_RADIANCE],
                    extensions={EMISSIVE_STRENGTH: {"emissiveStrength": peak}})


def gltf(scene_name, materials, assign, uv_meshes=()):
    """assign: mesh name -> material name (default "white"); uv_meshes get TEXCOORD_0."""
    meshes = box_meshes()
    for mesh in meshes:
        mesh.material = assign.get(mesh.name, "white")
        mesh.has_uv = mesh.name in uv_meshes
    return document(scene_name, meshes, materials, [camera(to_gltf(CAMERA_MM), YFOV)], extras=SOURCE)


WALLS = {"light": "light", "left_wall": "red", "right_wall": "green"}


def cornell():
    return gltf("cornell", [diffuse("white", WHITE), diffuse("red", RED), diffuse("green", GREEN),
                            light_material()], WALLS)


def cornell_glossy():
    return gltf("cornell-glossy", [
        diffuse("white", WHITE), diffuse("red", RED), diffuse("green", GREEN), light_material(),
        material("rough_metal", (0.8, 0.75, 0.65), 1, 0.3),  # light grey-gold
        material("glossy_white", WHITE, 0, 0.15),  # dielectric: coloured diffuse under a clear gloss
        material("brushed_metal", (0.91, 0.92, 0.92), 1, 0.35,  # aluminium-like
                 extensions={ANISOTROPY: {"anisotropyStrength": 0.8, "anisotropyRotation": 0.0}}),
    ], WALLS | {"floor": "rough_metal", "tall_block": "glossy_white", "short_block": "brushed_metal"},
        uv_meshes=("short_block",))
