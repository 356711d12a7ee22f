"""tableau: brushed-metal objects on a brushed-metal table, lit only by the
bounce of a spot aimed at the ceiling (the VSL paper's Anisotropic Tableau:
a hard case where standard VPLs capture almost no indirect light)."""

import math

from .gltf import brushed, camera, check, diffuse, document, dot, look_at, spot, sub
from .mesh import Mesh, box, check_spot_lands_on, lathe, quad, room_faces

ROOM = ((-2.0, 0.0, -2.0), (2.0, 2.6, 2.0))
TABLE_TOP = ((-0.75, 0.72, -0.45), (0.75, 0.76, 0.45))
TOP_Y = TABLE_TOP[1][1]
SEGMENTS = 40

EYE, TARGET = (0.0, 1.2, 1.25), (0.0, 0.86, -0.08)
SPOT_AT, SPOT_TARGET = (0.0, 1.9, 0.5), (0.0, 2.6, -0.6)

# Profiles (r, y) in metres, smooth runs creased where they meet.
VASE = [[(0.0, 0.0), (0.07, 0.0)],  # base, facing down
        [(0.07, 0.0), (0.095, 0.04), (0.115, 0.10), (0.11, 0.16), (0.085, 0.23), (0.055, 0.29),
         (0.048, 0.33), (0.056, 0.37), (0.065, 0.38)],  # body up to the lip
        [(0.065, 0.38), (0.055, 0.38)],  # rim, facing up
        [(0.055, 0.38), (0.045, 0.35), (0.04, 0.33), (0.0, 0.32)]]  # into the neck
BOWL = [[(0.0, 0.0), (0.06, 0.0)],  # foot, facing down
        [(0.06, 0.0), (0.065, 0.012)],
        [(0.065, 0.012), (0.10, 0.03), (0.135, 0.06), (0.155, 0.09), (0.165, 0.11)],  # outer wall
        [(0.165, 0.11), (0.155, 0.11)],  # rim
        [(0.155, 0.11), (0.145, 0.09), (0.125, 0.065), (0.09, 0.04), (0.045, 0.028), (0.0, 0.025)]]  # inside
SPHERE_R = 0.11
# round(): sin(pi) is 1e-16, not 0, and the lathe closes a pole only at r == 0.
SPHERE = [[(round(SPHERE_R * math.sin(math.pi * k / 16), 12), -SPHERE_R * math.cos(math.pi * k / 16))
           for k in range(17)]]


def scene():
    materials = [
        diffuse("wall", (0.75, 0.72, 0.66)),
        diffuse("back_wall", (0.72, 0.6, 0.45)),  # warm plaster
        diffuse("ceiling", (0.8, 0.8, 0.8)),
        diffuse("floor", (0.35, 0.27, 0.2)),  # dark wood
        diffuse("table_legs", (0.08, 0.08, 0.08)),
        brushed("brushed_steel", (0.7, 0.71, 0.72), 0.3),  # the table top, brushed along x
        brushed("brushed_gold", (1.0, 0.78, 0.34), 0.3),
        brushed("brushed_aluminium", (0.91, 0.92, 0.92), 0.25),
        brushed("brushed_copper", (0.95, 0.64, 0.54), 0.35),
    ]
    meshes = []
    lo, hi = ROOM
    mid = tuple((a + b) / 2 for a, b in zip(lo, hi))
    for name, corners in room_faces(lo, hi).items():
        m = Mesh(name, name if name in ("back_wall", "ceiling", "floor") else "wall")
        quad(m, corners)
        meshes.append(m.check_faces(lambda n, c: dot(n, sub(mid, c)) > 0.0))

    meshes.append(box(Mesh("table_top", "brushed_steel", has_uv=True), *TABLE_TOP))
    legs = Mesh("table_legs", "table_legs")
    (x0, _, z0), (x1, y1, z1) = TABLE_TOP
    for x in (x0 + 0.06, x1 - 0.11):
        for z in (z0 + 0.06, z1 - 0.11):
            box(legs, (x, 0.0, z), (x + 0.05, y1 - 0.04, z + 0.05))
    meshes.append(legs)

    for name, mat, profile, (x, y, z) in [
            ("vase", "brushed_gold", VASE, (-0.33, TOP_Y, -0.16)),
            ("sphere", "brushed_aluminium", SPHERE, (0.0, TOP_Y + SPHERE_R, 0.08)),
            ("bowl", "brushed_copper", BOWL, (0.33, TOP_Y, -0.12))]:
        m = lathe(Mesh(name, mat, has_uv=True), profile, SEGMENTS, (x, y, z))
        if name == "sphere":
            meshes.append(m.check_faces(lambda n, c: dot(n, sub(c, (x, y, z))) > 0.0))
        else:  # the open tops' insides face the axis
            meshes.append(m.check_faces())

    light = spot("ceiling_spot", SPOT_AT, SPOT_TARGET, 150.0, math.radians(25.0), math.radians(20.0))
    # The light reaches the tableau only by bouncing: its whole cone lands on the room.
    check_spot_lands_on(light, meshes, {"ceiling", "back_wall", "left_wall", "right_wall", "front_wall"})
    check(all("emissiveFactor" not in m for m in materials), "tableau: the camera must see no emitter")
    return document("tableau", meshes, materials, [camera(EYE, math.radians(40.0), look_at(EYE, TARGET))],
                    [light], extras={"description": __doc__.split("\n")[0]})
