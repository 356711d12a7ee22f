"""hall: a round hall of curved metal panels with no diffuse part, lit only by
a spot aimed at the panel behind the camera (the VSL paper's Disney Concert
Hall: standard VPLs capture no reflection from the walls)."""

import math

from .gltf import camera, check, diffuse, document, dot, look_at, material, spot
from .mesh import Mesh, box, check_spot_lands_on, lathe

R0, H, LEAN = 3.2, 3.4, 0.6  # floor radius, height, how far the top leans in
ROWS, SEGMENTS = 10, 20  # profile rows; columns per panel (4 panels)

EYE, TARGET = (0.0, 2.2, 2.5), (0.0, 0.6, -1.5)
SPOT_AT, SPOT_TARGET = (0.0, 3.0, -2.0), (0.0, 1.8, 3.0)

# The ring, counter-clockwise from above: theta = 90 degrees is the back (-z).
PANELS = [("stage_panel", 45.0, 135.0), ("left_panel", 135.0, 225.0),
          ("front_panel", 225.0, 315.0), ("right_panel", 315.0, 405.0)]


def radius(y):
    return R0 - LEAN * (y / H) ** 2


def ring(y):
    """The panels' points at height y, in the lathe's own arithmetic so the floor and ceiling meet them exactly."""
    pts = []
    for _, a0, a1 in PANELS:
        t0, t1 = math.radians(a0), math.radians(a1)
        for i in range(SEGMENTS):
            th = t0 + (t1 - t0) * i / SEGMENTS
            pts.append((radius(y) * math.cos(th), y, -radius(y) * math.sin(th)))
    return pts


def disc(name, mat, y, up):
    """A fan closing the ring at height y, facing up or down."""
    m = Mesh(name, mat)
    n = (0.0, 1.0 if up else -1.0, 0.0)
    c = m.vertex((0.0, y, 0.0), n)
    ids = [m.vertex(p, n) for p in ring(y)]
    for i in range(len(ids)):
        a, b = ids[i], ids[(i + 1) % len(ids)]
        m.tri(c, a, b) if up else m.tri(c, b, a)
    return m.check_faces(lambda nn, cc: nn[1] * n[1] > 0.999)


def scene():
    materials = [
        diffuse("floor", (0.55, 0.4, 0.28)),  # light wood
        diffuse("ceiling", (0.7, 0.7, 0.7)),
        material("stainless", (0.9, 0.9, 0.92), 1, 0.35),
        material("brass", (0.95, 0.78, 0.5), 1, 0.2),
        material("steel", (0.75, 0.76, 0.78), 1, 0.2),
        diffuse("stage", (0.45, 0.3, 0.18)),  # dark wood
        diffuse("seats", (0.6, 0.12, 0.1)),  # red, so their reflections are easy to spot
    ]
    assign = {"stage_panel": "brass", "left_panel": "steel", "front_panel": "stainless", "right_panel": "steel"}
    meshes = [disc("floor", "floor", 0.0, True), disc("ceiling", "ceiling", H, False),
              box(Mesh("stage", "stage"), (-1.2, 0.0, -2.6), (1.2, 0.35, -1.7))]
    seats = Mesh("seats", "seats")
    for row in range(4):  # two blocks a row either side of an aisle
        z = -1.0 + 0.7 * row
        for x0, x1 in ((-1.8, -0.3), (0.3, 1.8)):
            box(seats, (x0, 0.0, z), (x1, 0.45, z + 0.4))
    meshes.append(seats)
    # Going down the profile puts the front faces towards the axis.
    profile = [[(radius(H * k / ROWS), H * k / ROWS) for k in range(ROWS, -1, -1)]]
    for name, a0, a1 in PANELS:
        m = lathe(Mesh(name, assign[name]), profile, SEGMENTS, theta0=math.radians(a0), theta1=math.radians(a1))
        meshes.append(m.check_faces(lambda n, c: dot(n, (-c[0], 0.0, -c[2])) > 0.0))  # facing the axis

    light = spot("wall_spot", SPOT_AT, SPOT_TARGET, 250.0, math.radians(15.0), math.radians(12.0))
    # Its whole cone lands on the panel behind the camera: the rest is lit by reflection off it.
    check_spot_lands_on(light, meshes, {"front_panel"})
    check(all(m["pbrMetallicRoughness"]["metallicFactor"] == 1.0 for m in materials
              if m["name"] in assign.values()), "hall: the panels must have no diffuse part")
    return document("hall", meshes, materials, [camera(EYE, math.radians(65.0), look_at(EYE, TARGET))],
                    [light], extras={"description": __doc__.split("\n")[0]})
