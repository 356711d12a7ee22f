"""Vector helpers, materials and the single-file glTF 2.0 writer.

Output is deterministic: insertion-ordered JSON, floats rounded to 6
significant digits (rnd) before they are packed or printed.
"""

import base64
import json
import math
import struct
import sys
import zlib

ANISOTROPY = "KHR_materials_anisotropy"
EMISSIVE_STRENGTH = "KHR_materials_emissive_strength"
SPECULAR = "KHR_materials_specular"
LIGHTS = "KHR_lights_punctual"

FLOAT, UNSIGNED_SHORT = 5126, 5123
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def check(ok, message):
    if not ok:  # not assert: python3 -O would skip it
        sys.exit(f"make_scenes.py: {message}")


def rnd(v):
    return float(f"{v:.6g}") + 0.0  # + 0.0 turns -0.0 into 0.0


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length(a):
    return math.sqrt(dot(a, a))


def normalize(a):
    n = length(a)
    check(n > 0.0, "degenerate triangle")
    return tuple(x / n for x in a)


def centroid(points):
    return tuple(sum(p[i] for p in points) / len(points) for i in range(3))


def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    """The node rotation (glTF quaternion x, y, z, w) whose local -Z points
    from eye to target with local +Y as close to up as it gets."""
    f = normalize(sub(target, eye))
    r = normalize(cross(f, up))
    u = cross(r, f)
    b = scale(f, -1.0)  # local +Z
    # Rotation matrix columns r, u, b; m[row][col].
    m = [[r[0], u[0], b[0]], [r[1], u[1], b[1]], [r[2], u[2], b[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2])
        q = (0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s)
    elif m[1][1] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2])
        q = ((m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1])
        q = ((m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s)
    if q[3] < 0.0:
        q = scale(q, -1.0)
    return [rnd(c) for c in q]


def rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    qv, w = q[:3], q[3]
    t = scale(cross(qv, v), 2.0)
    return add(add(v, scale(t, w)), cross(qv, t))


def png_rgb(width, height, pixel):
    """A deterministic RGB8 PNG: pixel(x, y) -> (r, g, b) in 0..255, rows
    filtered with 0 and stored in uncompressed deflate blocks (so the bytes do
    not depend on the zlib that writes them)."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        for x in range(width):
            raw += bytes(max(0, min(255, int(round(c)))) for c in pixel(x, y))
    stored = bytearray(b"\x78\x01")
    for start in range(0, len(raw), 65535):
        block = raw[start:start + 65535]
        final = 1 if start + 65535 >= len(raw) else 0
        stored += struct.pack("<BHH", final, len(block), 0xFFFF ^ len(block)) + block
    stored += struct.pack(">I", zlib.adler32(bytes(raw)))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", bytes(stored)) + chunk(b"IEND", b""))


def material(name, base, metallic, roughness, extensions=None, emissive=None, double_sided=False):
    m = {"name": name,
         "pbrMetallicRoughness": {"baseColorFactor": [rnd(c) for c in base] + [1.0],
                                  "metallicFactor": float(metallic), "roughnessFactor": float(roughness)}}
    if emissive:
        m["emissiveFactor"] = [rnd(c) for c in emissive]
    if extensions:
        m["extensions"] = extensions
    if double_sided:
        m["doubleSided"] = True
    return m


def diffuse(name, rgb):
    return material(name, rgb, 0, 1)


def brushed(name, rgb, roughness, strength=0.8, rotation=0.0):
    """A metal with KHR_materials_anisotropy; give its meshes TEXCOORD_0."""
    return material(name, rgb, 1, roughness,
                    extensions={ANISOTROPY: {"anisotropyStrength": strength, "anisotropyRotation": rotation}})


class Buffer:
    def __init__(self):
        self.data, self.views, self.accessors = bytearray(), [], []

    def add(self, fmt, rows, gltf_type, component, target, bounds=False):
        start = len(self.data)
        for row in rows:
            self.data += struct.pack("<" + fmt * len(row), *row)
        self.views.append({"buffer": 0, "byteOffset": start, "byteLength": len(self.data) - start,
                           "target": target})
        while len(self.data) % 4:  # keep every view 4-byte aligned
            self.data.append(0)
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": len(rows),
               "type": gltf_type}
        if bounds:  # required for POSITION by the glTF spec
            acc["min"] = [min(r[i] for r in rows) for i in range(len(rows[0]))]
            acc["max"] = [max(r[i] for r in rows) for i in range(len(rows[0]))]
        self.accessors.append(acc)
        return len(self.accessors) - 1


def camera(translation, yfov, rotation=None, znear=0.01):
    return {"translation": [rnd(c) for c in translation], "rotation": rotation, "yfov": rnd(yfov), "znear": znear}


def spot(name, position, target, intensity, outer, inner, color=(1.0, 1.0, 1.0)):
    """A KHR_lights_punctual spot at position aimed at target (angles in radians)."""
    return {"name": name, "translation": [rnd(c) for c in position], "rotation": look_at(position, target),
            "light": {"name": name, "type": "spot", "color": [rnd(c) for c in color], "intensity": rnd(intensity),
                      "spot": {"innerConeAngle": rnd(inner), "outerConeAngle": rnd(outer)}}}


def document(scene_name, meshes, materials, cameras, lights=(), extras=None, images=()):
    """meshes: objects with name, material (a material name), positions,
    normals, uvs (TEXCOORD_0 when has_uv), indices and optionally tangents.
    images: (name, PNG bytes) pairs, texture i sampling image i with
    repeating wrap; materials refer to them by index."""
    names = [m["name"] for m in materials]
    buf = Buffer()
    nodes = []
    for i, cam in enumerate(cameras):
        node = {"name": "camera" if i == 0 else f"camera{i}", "camera": i, "translation": cam["translation"]}
        if cam["rotation"] is not None:
            node["rotation"] = cam["rotation"]
        nodes.append(node)
    gl_meshes = []
    for mesh in meshes:
        check(len(mesh.positions) < 65536, f"{mesh.name}: too many vertices for 16-bit indices")
        attrs = {"POSITION": buf.add("f", mesh.positions, "VEC3", FLOAT, ARRAY_BUFFER, bounds=True),
                 "NORMAL": buf.add("f", mesh.normals, "VEC3", FLOAT, ARRAY_BUFFER)}
        if getattr(mesh, "tangents", None):
            check(len(mesh.tangents) == len(mesh.positions), f"{mesh.name}: a tangent for every vertex or none")
            attrs["TANGENT"] = buf.add("f", mesh.tangents, "VEC4", FLOAT, ARRAY_BUFFER)
        if mesh.has_uv:
            attrs["TEXCOORD_0"] = buf.add("f", mesh.uvs, "VEC2", FLOAT, ARRAY_BUFFER)
        indices = buf.add("H", [(i,) for i in mesh.indices], "SCALAR", UNSIGNED_SHORT, ELEMENT_ARRAY_BUFFER)
        check(mesh.material in names, f"{mesh.name}: unknown material {mesh.material}")
        gl_meshes.append({"name": mesh.name, "primitives": [
            {"attributes": attrs, "indices": indices, "material": names.index(mesh.material)}]})
        nodes.append({"name": mesh.name, "mesh": len(gl_meshes) - 1})
    for i, light in enumerate(lights):
        nodes.append({"name": light["name"], "translation": light["translation"], "rotation": light["rotation"],
                      "extensions": {LIGHTS: {"light": i}}})

    used = sorted({ext for m in materials for ext in m.get("extensions", {})} | ({LIGHTS} if lights else set()))
    asset = {"version": "2.0", "generator": "vsl tools/make_scenes.py"}
    if extras:
        asset["extras"] = extras
    doc = {"asset": asset, "extensionsUsed": used}
    if lights:
        doc["extensions"] = {LIGHTS: {"lights": [light["light"] for light in lights]}}
    doc |= {"scene": 0,
            "scenes": [{"name": scene_name, "nodes": list(range(len(nodes)))}],
            "nodes": nodes,
            "cameras": [{"name": "camera" if i == 0 else f"camera{i}", "type": "perspective",
                         "perspective": {"yfov": cam["yfov"], "aspectRatio": 1.0, "znear": cam["znear"]}}
                        for i, cam in enumerate(cameras)],
            "meshes": gl_meshes,
            "materials": materials}
    if images:
        doc |= {"images": [{"name": n, "mimeType": "image/png",
                            "uri": "data:image/png;base64," + base64.b64encode(png).decode()} for n, png in images],
                "samplers": [{"wrapS": 10497, "wrapT": 10497}],
                "textures": [{"sampler": 0, "source": i} for i in range(len(images))]}
    doc |= {"accessors": buf.accessors,
            "bufferViews": buf.views,
            "buffers": [{"byteLength": len(buf.data),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(buf.data).decode()}]}
    return json.dumps(doc, indent=1) + "\n"
