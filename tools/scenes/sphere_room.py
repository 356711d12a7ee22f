"""sphere_room: a room lit by a ceiling lamp, holding six finely tessellated
spheres (icospheres of 81,920 triangles each, 491,532 triangles in all): the
large-scene case of issue 14, whose triangles are curved surface that shadow
simplification cannot collapse the way it collapses a split plane. A
demonstration for docs/bench.md and the README's large-scene figures, not a
built-in (its file is about 20 MB)."""

import math

from .gltf import camera, diffuse, document, dot, look_at, material, sub
from .mesh import Mesh, box, icosphere, quad


def scene(subdivisions=6):
    materials = [diffuse("walls", (0.7, 0.68, 0.64)), diffuse("floor", (0.55, 0.45, 0.35)),
                 material("lamp", (0.0, 0.0, 0.0), 0, 1, emissive=(1.0, 1.0, 1.0),
                          extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 12.0}}),
                 material("gold", (1.0, 0.78, 0.34), 1, 0.2), material("steel", (0.62, 0.62, 0.64), 1, 0.4),
                 material("plastic", (0.7, 0.08, 0.06), 0, 0.3), diffuse("chalk", (0.8, 0.8, 0.78)),
                 material("copper", (0.95, 0.64, 0.54), 1, 0.3), material("glaze", (0.1, 0.3, 0.7), 0, 0.15)]
    meshes = [box(Mesh("room", "walls"), (-2.0, 0.0, -2.0), (2.0, 2.6, 2.0), inward=True)]
    floor = Mesh("rug", "floor")
    quad(floor, [(-1.6, 0.002, 1.4), (1.6, 0.002, 1.4), (1.6, 0.002, -1.4), (-1.6, 0.002, -1.4)])
    meshes.append(floor.check_faces(lambda n, c: n[1] > 0.0))
    lamp = Mesh("lamp", "lamp")
    quad(lamp, [(-0.4, 2.59, -0.4), (0.4, 2.59, -0.4), (0.4, 2.59, 0.4), (-0.4, 2.59, 0.4)])
    meshes.append(lamp.check_faces(lambda n, c: n[1] < 0.0))
    v, faces = icosphere(subdivisions)
    spheres = [((-1.1, 0.45, -0.8), 0.45, "gold"), ((0.0, 0.35, -1.0), 0.35, "steel"),
               ((1.1, 0.5, -0.7), 0.5, "plastic"), ((-1.0, 0.3, 0.6), 0.3, "chalk"),
               ((0.1, 0.4, 0.4), 0.4, "copper"), ((1.05, 0.3, 0.7), 0.3, "glaze")]
    for k, (centre, r, mat) in enumerate(spheres):
        s = Mesh(f"sphere{k}", mat)
        ids = [s.vertex(tuple(ci + r * x for ci, x in zip(centre, p)), p) for p in v]
        for a, b, c in faces:
            s.tri(ids[a], ids[b], ids[c])
        meshes.append(s)
    eye, target = (0.0, 1.45, 1.9), (0.0, 0.45, -0.6)
    return document("sphere_room", meshes, materials, [camera(eye, math.radians(65.0), look_at(eye, target))],
                    extras={"description": __doc__.split("\n")[0]})
