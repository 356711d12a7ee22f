"""Indexed triangle meshes built in world space, their winding checks, and a
small ray caster for checking where a spot light lands."""

import math

from .gltf import add, centroid, check, cross, dot, normalize, rnd, rotate, scale, sub


class Mesh:
    """An indexed mesh; vertices are rounded as they are added, so the checks
    see exactly the numbers that are written."""

    def __init__(self, name, material, has_uv=False):
        self.name, self.material, self.has_uv = name, material, has_uv
        self.positions, self.normals, self.uvs, self.indices = [], [], [], []
        self.tangents = []  # TANGENT (x, y, z, w) when given, one per vertex; else the loader derives them

    def vertex(self, p, n, uv=(0.0, 0.0), tangent=None):
        self.positions.append(tuple(rnd(c) for c in p))
        self.normals.append(tuple(rnd(c) for c in normalize(n)))
        self.uvs.append((rnd(uv[0]), rnd(uv[1])))
        if tangent is not None:
            self.tangents.append(tuple(rnd(c) for c in tangent))
        return len(self.positions) - 1

    def tri(self, a, b, c):
        self.indices += [a, b, c]

    def triangles(self):
        for t in range(0, len(self.indices), 3):
            yield [self.positions[i] for i in self.indices[t:t + 3]], [self.normals[i] for i in self.indices[t:t + 3]]

    @property
    def triangle_count(self):
        return len(self.indices) // 3

    def check_faces(self, front=None, first=0):
        """Every triangle from the first-th on: its counter-clockwise (glTF
        front face) normal must agree with its shading normals (which come
        from the shape, not the winding) and satisfy front(normal, centroid)."""
        for tri, normals in list(self.triangles())[first:]:
            n = normalize(cross(sub(tri[1], tri[0]), sub(tri[2], tri[0])))
            check(all(dot(n, s) > 0.0 for s in normals), f"{self.name}: shading normals face the back")
            check(front is None or front(n, centroid(tri)), f"{self.name}: front face points the wrong way")
        return self


def quad(mesh, corners, uv_scale=1.0):
    """A flat quad, counter-clockwise seen from its front; u runs along the
    first edge (the brushing direction), v across it."""
    n = normalize(cross(sub(corners[1], corners[0]), sub(corners[2], corners[0])))
    t = normalize(sub(corners[1], corners[0]))
    b = cross(n, t)
    ids = [mesh.vertex(p, n, (uv_scale * dot(sub(p, corners[0]), t), uv_scale * dot(sub(p, corners[0]), b)))
           for p in corners]
    mesh.tri(ids[0], ids[1], ids[2])
    mesh.tri(ids[0], ids[2], ids[3])


def box(mesh, lo, hi, inward=False):
    """An axis-aligned box of flat quads facing out (or in, for a room). The
    first edge of the top, bottom, front and back faces runs along x, of the
    two end faces along z."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    first = mesh.triangle_count
    faces = [
        [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)],  # top, +y
        [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],  # bottom, -y
        [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],  # front, +z
        [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)],  # back, -z
        [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)],  # +x
        [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],  # -x
    ]
    for f in faces:
        quad(mesh, f[::-1] if inward else f)
    mid = centroid([lo, hi])
    sign = -1.0 if inward else 1.0
    return mesh.check_faces(lambda n, c: sign * dot(n, sub(c, mid)) > 0.0, first)


def room_faces(lo, hi):
    """The six inward-facing quads of a room, by name."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return {
        "floor": [(x0, y0, z1), (x1, y0, z1), (x1, y0, z0), (x0, y0, z0)],
        "ceiling": [(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)],
        "back_wall": [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)],
        "front_wall": [(x1, y0, z1), (x0, y0, z1), (x0, y1, z1), (x1, y1, z1)],
        "left_wall": [(x0, y0, z1), (x0, y0, z0), (x0, y1, z0), (x0, y1, z1)],
        "right_wall": [(x1, y0, z0), (x1, y0, z1), (x1, y1, z1), (x1, y1, z0)],
    }


def lathe(mesh, runs, segments, centre=(0.0, 0.0, 0.0), theta0=0.0, theta1=2.0 * math.pi):
    """A surface of revolution about the vertical axis through centre.

    runs: smooth polylines of (r, y) profile points, creased where one run
    meets the next. The front face lies to the right of the profile's
    direction in the (r, y) plane: going up, it faces away from the axis;
    going down, towards it. A point at r = 0 closes the surface with a fan.
    Point (r, theta) sits at (r cos theta, y, -r sin theta), so theta runs
    counter-clockwise seen from above; u = theta / (2 pi) runs around (the
    brushing direction), v along the profile (arc length). TANGENT is written
    too, exactly along u: tangents derived from the UVs would lean by half a
    segment at the seam, where only one side's triangles touch a vertex.
    """
    cols = [theta0 + (theta1 - theta0) * i / segments for i in range(segments + 1)]
    for run in runs:
        seg_d = [normalize((r1 - r0, y1 - y0)) for (r0, y0), (r1, y1) in zip(run, run[1:])]
        arc = [0.0]
        for (r0, y0), (r1, y1) in zip(run, run[1:]):
            arc.append(arc[-1] + math.hypot(r1 - r0, y1 - y0))
        rings = []
        for j, (r, y) in enumerate(run):
            dr, dy = normalize(add(seg_d[max(j - 1, 0)], seg_d[min(j, len(seg_d) - 1)]))
            nr, ny = dy, -dr  # the profile's right side
            if r == 0.0:  # on the axis: straight up or down
                nr, ny = 0.0, math.copysign(1.0, ny)
            ring = []
            for th in cols:
                c, s = math.cos(th), math.sin(th)
                p = (centre[0] + r * c, centre[1] + y, centre[2] - r * s)
                n, t = (nr * c, ny, -nr * s), (-s, 0.0, -c)  # t = dP/dtheta, unit
                w = 1.0 if dot(cross(n, t), (dr * c, dy, -dr * s)) >= 0.0 else -1.0  # bitangent along v
                ring.append(mesh.vertex(p, n, (th / (2.0 * math.pi), arc[j]), t + (w,)))
            rings.append(ring)
        for j in range(len(run) - 1):
            a, b = rings[j], rings[j + 1]
            for i in range(segments):
                if run[j][0] > 0.0:
                    mesh.tri(a[i], a[i + 1], b[i + 1])
                if run[j + 1][0] > 0.0:
                    mesh.tri(a[i], b[i + 1], b[i])
    return mesh


def icosphere(subdivisions):
    """Unit icosphere: vertices and counter-clockwise-from-outside faces."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    v = [normalize(p) for p in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                                (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
         (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        mid = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                v.append(normalize(add(v[a], v[b])))
                mid[key] = len(v) - 1
            return mid[key]

        g = []
        for a, b, c in f:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return v, f


def hit_triangle(o, d, tri):
    """Distance along the unit ray o + s d to triangle tri (Moller-Trumbore), or None."""
    e1, e2 = sub(tri[1], tri[0]), sub(tri[2], tri[0])
    p = cross(d, e2)
    det = dot(e1, p)
    if abs(det) < 1e-12:
        return None
    inv = 1.0 / det
    s = sub(o, tri[0])
    u = dot(s, p) * inv
    if u < 0.0 or u > 1.0:
        return None
    q = cross(s, e1)
    v = dot(d, q) * inv
    if v < 0.0 or u + v > 1.0:
        return None
    dist = dot(e2, q) * inv
    return dist if dist > 1e-6 else None


def first_hit(o, d, meshes):
    """(mesh name, distance) of the first surface along the ray, or (None, inf)."""
    best, name = math.inf, None
    for mesh in meshes:
        for tri, _ in mesh.triangles():
            s = hit_triangle(o, d, tri)
            if s is not None and s < best:
                best, name = s, mesh.name
    return name, best


def cone_directions(axis, half_angle, rings=3, per_ring=16):
    """The axis and rings of directions out to half_angle about it."""
    axis = normalize(axis)
    helper = (1.0, 0.0, 0.0) if abs(axis[0]) < 0.9 else (0.0, 1.0, 0.0)
    e1 = normalize(cross(axis, helper))
    e2 = cross(axis, e1)
    dirs = [axis]
    for k in range(1, rings + 1):
        a = half_angle * k / rings
        for i in range(per_ring):
            phi = 2.0 * math.pi * i / per_ring
            dirs.append(normalize(add(scale(axis, math.cos(a)),
                                      add(scale(e1, math.sin(a) * math.cos(phi)),
                                          scale(e2, math.sin(a) * math.sin(phi))))))
    return dirs


def check_spot_lands_on(light, meshes, allowed):
    """Every ray in the spot's cone must first meet a mesh named in allowed."""
    o = tuple(light["translation"])
    axis = rotate(light["rotation"], (0.0, 0.0, -1.0))
    for d in cone_directions(axis, light["light"]["spot"]["outerConeAngle"]):
        name, _ = first_hit(o, d, meshes)
        check(name in allowed, f"spot {light['name']}: a ray in its cone meets {name}, not one of {sorted(allowed)}")
