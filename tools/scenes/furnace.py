"""furnace: pbrt's white furnace. Inside a closed Lambert sphere of albedo 0.5
that emits 0.5, radiance is 0.5 / (1 - 0.5) = 1 everywhere."""

import math

from .gltf import SPECULAR, camera, cross, document, dot, material, rnd, sub
from .mesh import Mesh, icosphere

RADIUS = 1.0
SUBDIVISIONS = 2  # 320 triangles


def scene():
    # specularFactor 0 leaves exactly Lambert; doubleSided so no side is dark.
    materials = [material("furnace", (0.5, 0.5, 0.5), 0, 1, emissive=(0.5, 0.5, 0.5), double_sided=True,
                          extensions={SPECULAR: {"specularFactor": 0.0}})]
    m = Mesh("sphere", "furnace")
    v, faces = icosphere(SUBDIVISIONS)
    for a, b, c in faces:
        # Reversed, so front faces point inward; rounded first, so the flat
        # normal is the written facet's own and the BRDF is exactly Lambert.
        tri = [tuple(rnd(RADIUS * x) for x in v[i]) for i in (a, c, b)]
        n = cross(sub(tri[1], tri[0]), sub(tri[2], tri[0]))
        m.tri(*[m.vertex(p, n) for p in tri])
    m.check_faces(lambda n, c: dot(n, c) < 0.0)
    return document("furnace", [m], materials, [camera((0.0, 0.0, 0.0), math.radians(60.0))],
                    extras={"description": __doc__.split("\n")[0]})
