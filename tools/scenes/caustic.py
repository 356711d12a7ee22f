"""caustic: what virtual lights cannot carry (a demonstration, not a built-in):
two spots aimed at a perfect mirror (roughness 0) and a near-mirror
(roughness 0.05) on a wall, which throw their beams down onto a diffuse
floor. A perfect mirror holds no virtual light, so no many-light method
carries its caustic; the near-mirror's lights carry it, smeared over their
spheres into blotches, where the path tracer resolves it."""

import math

from .gltf import camera, diffuse, document, dot, look_at, material, spot, sub
from .mesh import Mesh, check_spot_lands_on, quad, room_faces

ROOM = ((-2.0, 0.0, -2.0), (2.0, 2.5, 2.0))


def scene():
    materials = [diffuse("wall", (0.6, 0.6, 0.6)), diffuse("floor", (0.8, 0.8, 0.8)),
                 material("mirror", (0.95, 0.95, 0.95), 1, 0.0),
                 material("near_mirror", (0.95, 0.95, 0.95), 1, 0.05)]
    meshes = []
    lo, hi = ROOM
    mid = tuple((a + b) / 2 for a, b in zip(lo, hi))
    for name, corners in room_faces(lo, hi).items():
        m = Mesh(name, "floor" if name == "floor" else "wall")
        quad(m, corners)
        meshes.append(m.check_faces(lambda n, c: dot(n, sub(mid, c)) > 0.0))
    # Two mirrors on the back wall (z = -2), their bottom edge 2 cm in front
    # of it, tilted 30 degrees down; a spot in front of each, at its height,
    # throws its beam off the mirror and down onto the floor.
    t = math.radians(30.0)
    for name, mat, x in (("mirror", "mirror", -0.9), ("near_mirror", "near_mirror", 0.9)):
        m = Mesh(name, mat)
        y0, y1, z0 = 1.2, 1.9, -1.98
        dz = (y1 - y0) * math.tan(t)
        quad(m, [(x - 0.35, y0, z0), (x + 0.35, y0, z0), (x + 0.35, y1, z0 + dz), (x - 0.35, y1, z0 + dz)])
        meshes.append(m.check_faces(lambda n, c: n[2] > 0.0 and n[1] < 0.0))
    lights = []
    for name, x in (("spot_mirror", -0.9), ("spot_near_mirror", 0.9)):
        light = spot(name, (x, 1.7, 0.8), (x, 1.55, -1.78), 40.0, math.radians(6.0), math.radians(4.0))
        check_spot_lands_on(light, meshes, {"mirror", "near_mirror"})
        lights.append(light)
    eye, target = (0.0, 2.2, 1.9), (0.0, 0.3, -0.8)
    return document("caustic", meshes, materials, [camera(eye, math.radians(60.0), look_at(eye, target))], lights,
                    extras={"description": __doc__.split("\n")[0]})
