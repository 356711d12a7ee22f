"""kitchen: a closed room lit only by a sun through a window (the VSL paper's
Kitchen, "mostly lit indirectly, with many glossy and anisotropic
materials"): everything the camera sees is lit by bounces off the sunlit
patch of a glossy floor, inside walls 15 cm thick."""

import math

from .gltf import SPECULAR, brushed, camera, check, diffuse, document, dot, look_at, material, normalize, rnd, scale, sub
from .mesh import Mesh, box, first_hit, quad, room_faces

# The room's inside, metres: x across, y up, z from the window wall (z = 0)
# to the far wall (z = 5). The shell around it is WALL thick.
ROOM = ((0.0, 0.0, 0.0), (4.0, 2.6, 5.0))
WALL = 0.15
WINDOW = ((0.8, 0.9), (3.2, 2.3))  # (x0, y0), (x1, y1) in the wall z = 0
SUN_ELEVATION = math.radians(55.0)
SUN = normalize((0.0, -math.sin(SUN_ELEVATION), math.cos(SUN_ELEVATION)))  # travel direction
SUN_E = 20.0  # W/m^2 on a surface facing it (lux read radiometrically)

EYE, TARGET = (2.0, 1.55, 0.35), (2.0, 1.0, 5.0)
YFOV = math.radians(65.0)


def wall_with_window(mesh, z, facing, frame, window):
    """The wall z = const facing +z (facing > 0) or -z, spanning frame
    ((x0, y0), (x1, y1)), as four quads around the window's opening."""
    (x0, y0), (x1, y1) = frame
    (wx0, wy0), (wx1, wy1) = window
    for (a0, b0), (a1, b1) in [((x0, y0), (wx0, y1)), ((wx1, y0), (x1, y1)), ((wx0, y0), (wx1, wy0)),
                               ((wx0, wy1), (wx1, y1))]:
        c = [(a0, b0, z), (a1, b0, z), (a1, b1, z), (a0, b1, z)]
        quad(mesh, c if facing > 0 else c[::-1])


def shell(meshes):
    """The room's inside (inward faces; the window wall's with a hole), the
    building's outside (outward faces, black) and the window's reveal: a
    closed solid WALL thick around the room, open only at the window."""
    (x0, y0, z0), (x1, y1, z1) = ROOM
    w = WALL
    mid = tuple((a + b) / 2 for a, b in zip(*ROOM))
    inside = {"floor": "oak_floor", "ceiling": "ceiling"}
    for name, corners in room_faces(*ROOM).items():
        if name == "back_wall":  # z = z0: the window wall, below
            continue
        m = Mesh(name, inside.get(name, "plaster"))
        quad(m, corners)
        meshes.append(m.check_faces(lambda n, c: dot(n, sub(mid, c)) > 0.0))
    window_wall = Mesh("window_wall", "plaster")
    wall_with_window(window_wall, z0, +1, ((x0, y0), (x1, y1)), WINDOW)
    meshes.append(window_wall.check_faces(lambda n, c: n[2] > 0.0))

    outside = Mesh("exterior", "exterior")
    lo, hi = (x0 - w, y0 - w, z0 - w), (x1 + w, y1 + w, z1 + w)
    outer_mid = tuple((a + b) / 2 for a, b in zip(lo, hi))
    for name, corners in room_faces(lo, hi).items():
        if name != "back_wall":
            quad(outside, corners[::-1])  # facing out
    wall_with_window(outside, z0 - w, -1, ((lo[0], lo[1]), (hi[0], hi[1])), WINDOW)
    meshes.append(outside.check_faces(lambda n, c: dot(n, sub(c, outer_mid)) > 0.0))

    (wx0, wy0), (wx1, wy1) = WINDOW
    reveal = Mesh("window_reveal", "plaster")
    quad(reveal, [(wx0, wy0, z0), (wx1, wy0, z0), (wx1, wy0, z0 - w), (wx0, wy0, z0 - w)])  # sill, facing up
    quad(reveal, [(wx0, wy1, z0 - w), (wx1, wy1, z0 - w), (wx1, wy1, z0), (wx0, wy1, z0)])  # head, facing down
    quad(reveal, [(wx0, wy0, z0 - w), (wx0, wy1, z0 - w), (wx0, wy1, z0), (wx0, wy0, z0)])  # left jamb, +x
    quad(reveal, [(wx1, wy0, z0), (wx1, wy1, z0), (wx1, wy1, z0 - w), (wx1, wy0, z0 - w)])  # right jamb, -x
    wc = ((wx0 + wx1) / 2, (wy0 + wy1) / 2)
    meshes.append(reveal.check_faces(lambda n, c: n[0] * (wc[0] - c[0]) + n[1] * (wc[1] - c[1]) > 0.0))


def scene():
    materials = [
        diffuse("plaster", (0.75, 0.73, 0.7)),
        diffuse("ceiling", (0.8, 0.8, 0.8)),
        material("oak_floor", (0.45, 0.3, 0.18), 0, 0.35),  # glossy dielectric: the sunlit patch
        material("cabinet", (0.82, 0.8, 0.76), 0, 0.25),  # glossy lacquer
        material("stone_top", (0.08, 0.08, 0.09), 0, 0.12),  # polished dark stone
        material("steel", (0.66, 0.66, 0.68), 1, 0.4),  # the fridge: rough metal
        brushed("brushed_steel", (0.72, 0.72, 0.74), 0.3),  # the backsplash, brushed along x
        material("red_lacquer", (0.55, 0.08, 0.06), 0, 0.3),  # the island
        material("shelf", (0.7, 0.68, 0.62), 0, 1, double_sided=True),  # one thin quad
        # The building's outside: black, so the sun's light on the roof and
        # the walls outside is gone and every virtual light is inside.
        material("exterior", (0.0, 0.0, 0.0), 0, 1, extensions={SPECULAR: {"specularFactor": 0.0}}),
    ]
    meshes = []
    shell(meshes)
    (x0, y0, z0), (x1, y1, z1) = ROOM

    # A counter along the far wall: lacquered body, stone top, and a brushed
    # steel backsplash just in front of the wall.
    meshes.append(box(Mesh("counter", "cabinet"), (0.4, 0.0, 4.4), (2.8, 0.9, z1)))
    meshes.append(box(Mesh("counter_top", "stone_top"), (0.35, 0.9, 4.35), (2.85, 0.94, z1)))
    splash = Mesh("backsplash", "brushed_steel", has_uv=True)
    quad(splash, [(2.8, 0.94, z1 - 0.01), (0.4, 0.94, z1 - 0.01), (0.4, 1.6, z1 - 0.01), (2.8, 1.6, z1 - 0.01)])
    meshes.append(splash.check_faces(lambda n, c: n[2] < 0.0))
    meshes.append(box(Mesh("fridge", "steel"), (3.0, 0.0, 4.3), (3.9, 1.9, z1)))
    meshes.append(box(Mesh("island", "red_lacquer"), (1.3, 0.0, 2.6), (2.7, 0.85, 3.4)))
    # A thin double-sided shelf on the east wall: a single quad, facing up.
    shelf = Mesh("shelf", "shelf")
    quad(shelf, [(3.7, 1.5, 3.5), (x1, 1.5, 3.5), (x1, 1.5, 1.5), (3.7, 1.5, 1.5)])
    meshes.append(shelf.check_faces(lambda n, c: n[1] > 0.0))

    check_sun_misses_the_view(meshes)
    sun_at = (2.0, 4.0, -3.0)
    sun = {"name": "sun", "translation": [rnd(c) for c in sun_at],
           "rotation": look_at(sun_at, tuple(a + b for a, b in zip(sun_at, SUN)), (0.0, 1.0, 0.0)),
           "light": {"name": "sun", "type": "directional", "color": [1.0, 0.96, 0.9], "intensity": SUN_E}}
    cam = camera(EYE, YFOV, look_at(EYE, TARGET))
    return document("kitchen", meshes, materials, [cam], lights=[sun],
                    extras={"description": __doc__.split("\n")[0]})


def check_sun_misses_the_view(meshes):
    """Sun rays through the window land on the floor between the window and
    the camera's view (or on the wall's thickness around it); the camera sees no floor
    that close."""
    (wx0, wy0), (wx1, wy1) = WINDOW
    floor = 0
    for i in range(5):
        for j in range(5):
            p = (wx0 + (wx1 - wx0) * (i + 0.5) / 5, wy0 + (wy1 - wy0) * (j + 0.5) / 5, 0.0)
            o = sub(p, scale(SUN, 1.0))
            name, dist = first_hit(o, SUN, meshes)
            check(name in ("floor", "window_reveal", "exterior"), f"kitchen: a sun ray through the window meets {name}")
            if name == "floor":
                floor += 1
                z = o[2] + dist * SUN[2]
                check(z < 1.9, f"kitchen: the sun patch reaches z = {z:.2f}, into the view")
    check(floor >= 15, f"kitchen: only {floor} of 25 sun rays through the window reach the floor")
    # The lowest view ray meets the floor beyond the patch.
    down = normalize(sub(TARGET, EYE))
    pitch = math.asin(down[1]) - YFOV / 2
    z_seen = EYE[2] + EYE[1] / math.tan(-pitch)
    check(z_seen > 2.0, f"kitchen: the camera sees the floor from z = {z_seen:.2f}")
