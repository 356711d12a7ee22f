"""courtyard: an open scene with no light of its own (a demonstration, not a
built-in), for environment lighting: a stone floor, a wall and a pillar that
cast sky and sun shadows, a glossy gold sphere, a rough steel block and a
diffuse box. tools/env_samples.sh lights it with tools/scenes/sky.py's sun
and sky and measures how many environment samples direct light needs."""

import math

from .gltf import camera, diffuse, document, dot, look_at, material, sub
from .mesh import Mesh, box, icosphere, quad


def scene():
    materials = [diffuse("stone", (0.55, 0.52, 0.48)), diffuse("plaster", (0.75, 0.72, 0.66)),
                 material("gold", (1.0, 0.78, 0.34), 1, 0.25), material("steel", (0.6, 0.6, 0.62), 1, 0.5),
                 diffuse("clay", (0.62, 0.3, 0.2))]
    meshes = []
    floor = Mesh("floor", "stone")
    quad(floor, [(-4.0, 0.0, 4.0), (4.0, 0.0, 4.0), (4.0, 0.0, -4.0), (-4.0, 0.0, -4.0)])
    meshes.append(floor.check_faces(lambda n, c: n[1] > 0.0))
    meshes.append(box(Mesh("wall", "plaster"), (-2.5, 0.0, -1.6), (2.0, 1.6, -1.35)))
    meshes.append(box(Mesh("pillar", "plaster"), (1.4, 0.0, -0.3), (1.75, 2.2, 0.05)))
    meshes.append(box(Mesh("block", "steel"), (-1.9, 0.0, -0.6), (-1.2, 0.45, 0.2)))
    meshes.append(box(Mesh("box", "clay"), (0.5, 0.0, 0.6), (1.0, 0.5, 1.1)))
    sphere = Mesh("sphere", "gold")
    v, faces = icosphere(3)
    centre, r = (-0.35, 0.55, 0.1), 0.55
    for a, b, c in faces:
        sphere.tri(*[sphere.vertex(tuple(ci + r * x for ci, x in zip(centre, v[i])), v[i]) for i in (a, b, c)])
    meshes.append(sphere.check_faces(lambda n, c: dot(n, sub(c, centre)) > 0.0))
    eye, target = (0.4, 2.6, 4.2), (-0.1, 0.4, -0.2)
    return document("courtyard", meshes, materials, [camera(eye, math.radians(50.0), look_at(eye, target))],
                    extras={"description": __doc__.split("\n")[0]})
