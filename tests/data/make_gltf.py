#!/usr/bin/env python3
"""Writes the glTF test files under tests/data (valid scenes) and
tests/data/malformed (one file per failure class the loader must refuse).

python3 stdlib only; deterministic. Run from anywhere:
    python3 tests/data/make_gltf.py
GLB variants are built at test time by tests/scene/gltf_test_util.h instead.
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
BAD = os.path.join(HERE, "malformed")


def f32(*v):
    return struct.pack("<%df" % len(v), *v)


def u16(*v):
    return struct.pack("<%dH" % len(v), *v)


def u8(*v):
    return struct.pack("<%dB" % len(v), *v)


def i16(*v):
    return struct.pack("<%dh" % len(v), *v)


def data_uri(blob, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(blob).decode())


class Gltf:
    """Accumulates one buffer and its views/accessors."""

    def __init__(self):
        self.blob = b""
        self.doc = {"asset": {"version": "2.0", "generator": "tests/data/make_gltf.py"},
                    "buffers": [], "bufferViews": [], "accessors": []}

    def view(self, data):
        while len(self.blob) % 4:
            self.blob += b"\0"
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, data, comp, count, type_, **extra):
        acc = {"bufferView": self.view(data), "componentType": comp, "count": count, "type": type_}
        acc.update(extra)
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def vec3(self, pts):
        return self.accessor(f32(*[c for p in pts for c in p]), 5126, len(pts), "VEC3")

    def vec2(self, pts):
        return self.accessor(f32(*[c for p in pts for c in p]), 5126, len(pts), "VEC2")

    def indices(self, idx):
        return self.accessor(u16(*idx), 5123, len(idx), "SCALAR")

    def finish(self):
        self.doc["buffers"] = [{"byteLength": len(self.blob), "uri": data_uri(self.blob)}]
        return self.doc


TRI = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]


def triangle_doc(normals=True, **prim_extra):
    """One triangle: node 0 -> mesh 0 in scene 0."""
    g = Gltf()
    attrs = {"POSITION": g.vec3(TRI)}
    if normals:
        attrs["NORMAL"] = g.vec3([(0, 0, 1)] * 3)
    prim = {"attributes": attrs, "indices": g.indices([0, 1, 2])}
    prim.update(prim_extra)
    g.doc["meshes"] = [{"primitives": [prim]}]
    g.doc["nodes"] = [{"mesh": 0}]
    g.doc["scenes"] = [{"nodes": [0]}]
    g.doc["scene"] = 0
    return g


def write(path, doc_or_text):
    text = doc_or_text if isinstance(doc_or_text, str) else json.dumps(doc_or_text, indent=1) + "\n"
    with open(path, "w") as f:
        f.write(text)


def quat(axis, degrees):
    s = math.sin(math.radians(degrees) / 2)
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(math.radians(degrees) / 2)]


def png_rgb(w, h, pixels):
    """A minimal RGB8 PNG (filter 0 per row)."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\0" + bytes(c for px in pixels[y * w:(y + 1) * w] for c in px) for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


# ---------------------------------------------------------------- valid files

def hierarchy():
    g = triangle_doc()
    g.doc["nodes"] = [
        {"name": "parent", "translation": [1, 0, 0], "rotation": quat((0, 0, 1), 90),
         "scale": [2, 2, 2], "children": [1]},
        {"name": "child", "translation": [0, 1, 0], "mesh": 0},
        {"name": "matrix", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1], "mesh": 0},
        {"name": "mirror", "scale": [-1, 1, 1], "mesh": 0},
        {"name": "unused", "mesh": 0},
    ]
    g.doc["scenes"] = [{"nodes": [0, 2, 3]}]
    return g.finish()


def flat_normals():
    g = Gltf()
    pos = g.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
    # triangle 3 is degenerate (repeats a vertex); TANGENT must be ignored without NORMAL
    tan = g.accessor(f32(*([0, 1, 0, 1] * 4)), 5126, 4, "VEC4")
    idx = g.indices([0, 1, 2, 0, 3, 1, 0, 1, 1])
    g.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": pos, "TANGENT": tan}, "indices": idx}]}]
    g.doc["nodes"] = [{"mesh": 0}]
    return g.finish()  # no scenes: every root node is drawn


def anisotropic():
    g = Gltf()
    quad = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    pos = g.vec3(quad)
    nrm = g.vec3([(0, 0, 1)] * 4)
    uv = g.vec2([(0, 0), (1, 0), (1, 1), (0, 1)])
    flat_uv = g.vec2([(0.5, 0.5)] * 4)
    idx = g.indices([0, 1, 2, 0, 2, 3])
    g.doc["extensionsUsed"] = ["KHR_materials_anisotropy"]
    g.doc["extensionsRequired"] = ["KHR_materials_anisotropy"]
    g.doc["materials"] = [{"name": "brushed", "extensions": {"KHR_materials_anisotropy": {
        "anisotropyStrength": 0.6, "anisotropyRotation": 0.5}}}]
    g.doc["meshes"] = [{"primitives": [
        {"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv}, "indices": idx, "material": 0},
        {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx, "material": 0},
        {"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": flat_uv}, "indices": idx, "material": 0},
    ]}]
    g.doc["nodes"] = [{"mesh": 0, "rotation": quat((0, 1, 0), 90)}]
    g.doc["scenes"] = [{"nodes": [0]}]
    return g.finish()


def degenerate():
    g = Gltf()
    degenerate_doc(g)
    return g.finish()


def degenerate_doc(g):
    """A lit floor with degenerate geometry for the extremes suite: a zero-area
    triangle, a collinear one, a 1e-20-sized one, and vertices whose normals are
    zero (the loader substitutes a unit normal)."""
    floor = [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1)]
    lamp = [(-0.25, 1.5, -0.25), (-0.25, 1.5, 0.25), (0.25, 1.5, 0.25), (0.25, 1.5, -0.25)]
    bad = [(0, 0.5, 0)] * 3 + [(0, 0.4, 0), (0.1, 0.4, 0), (0.2, 0.4, 0)] + \
          [(0, 0.3, 0), (1e-20, 0.3, 0), (0, 0.3, 1e-20)] + [(-0.5, 0.2, -0.5), (0.5, 0.2, -0.5), (0, 0.6, 0.5)]
    pos = g.vec3(floor + lamp + bad)
    nrm = g.vec3([(0, 1, 0)] * 4 + [(0, -1, 0)] * 4 + [(0, 0, 0)] * 12)
    floor_idx = g.indices([0, 2, 1, 0, 3, 2])
    lamp_idx = g.indices([4, 6, 5, 4, 7, 6])
    bad_idx = g.indices(list(range(8, 20)))
    g.doc["extensionsUsed"] = ["KHR_materials_emissive_strength"]
    g.doc["materials"] = [
        {"name": "floor", "pbrMetallicRoughness": {"metallicFactor": 0.0, "roughnessFactor": 0.6}},
        {"name": "lamp", "emissiveFactor": [1, 1, 1],
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 10}}},
        {"name": "shards", "doubleSided": True, "pbrMetallicRoughness": {"metallicFactor": 1.0, "roughnessFactor": 0.2}},
    ]
    g.doc["meshes"] = [{"primitives": [
        {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": floor_idx, "material": 0},
        {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": lamp_idx, "material": 1},
        {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": bad_idx, "material": 2},
    ]}]
    g.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.01}}]
    g.doc["nodes"] = [{"mesh": 0}, {"camera": 0, "translation": [0, 0.8, 2.2], "rotation": quat((1, 0, 0), -15)}]
    g.doc["scenes"] = [{"nodes": [0, 1]}]
    g.doc["scene"] = 0
    return g.doc


def lights():
    g = triangle_doc()
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "bulb", "type": "point", "color": [1, 0.5, 0.25], "intensity": 10},
        {"name": "cone", "type": "spot", "intensity": 2.5, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        {"name": "sun", "type": "directional", "intensity": 3.5},
    ]}}
    g.doc["nodes"] = [
        {"mesh": 0},
        {"translation": [1, 2, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"translation": [0, 5, 0], "rotation": quat((1, 0, 0), -90), "extensions": {"KHR_lights_punctual": {"light": 1}}},
        {"rotation": quat((0, 1, 0), 180), "children": [4]},
        {"translation": [0, 0, 2], "extensions": {"KHR_lights_punctual": {"light": 2}}},
    ]
    g.doc["scenes"] = [{"nodes": [0, 1, 2, 3]}]
    return g.finish()


def camera_emissive():
    g = triangle_doc(material=0)
    g.doc["meshes"][0]["primitives"].append(dict(g.doc["meshes"][0]["primitives"][0]))
    del g.doc["meshes"][0]["primitives"][1]["material"]  # gets the default material
    g.doc["extensionsUsed"] = ["KHR_materials_emissive_strength", "KHR_materials_ior", "KHR_materials_specular"]
    g.doc["materials"] = [{
        "name": "lamp", "doubleSided": True, "emissiveFactor": [1, 0.5, 0.25],
        "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1], "metallicFactor": 0.25, "roughnessFactor": 0.75},
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4},
                       "KHR_materials_ior": {"ior": 1.45},
                       "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [0.9, 0.8, 0.7]}}}]
    g.doc["cameras"] = [
        {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}},
        {"name": "main", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100}},
    ]
    g.doc["nodes"] = [
        {"mesh": 0},
        {"camera": 0, "translation": [0, 0, 9]},
        {"camera": 1, "translation": [0, 1, 5], "rotation": quat((0, 1, 0), 90)},
    ]
    g.doc["scenes"] = [{"nodes": [0, 1, 2]}]
    return g.finish()


def textured():
    g = Gltf()
    pos = g.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    uv = g.accessor(u16(0, 0, 65535, 0, 0, 65535), 5123, 3, "VEC2", normalized=True)
    idx = g.accessor(u8(0, 1, 2), 5121, 3, "SCALAR")
    png = png_rgb(2, 2, [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)])
    g.doc["images"] = [{"uri": data_uri(png, "image/png")}]
    g.doc["samplers"] = [{}]
    g.doc["textures"] = [{"source": 0, "sampler": 0}, {"source": 0}]
    g.doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
                          {"pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}]
    g.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv}, "indices": idx, "material": 0},
                                       {"attributes": {"POSITION": pos}, "material": 1}]}]
    g.doc["nodes"] = [{"mesh": 0}]
    g.doc["scenes"] = [{"nodes": [0]}]
    return g.finish()


def external_bin():
    """A .gltf whose buffer is tri.bin next to it."""
    blob = f32(*[c for p in TRI for c in p])
    with open(os.path.join(HERE, "tri.bin"), "wb") as f:
        f.write(blob)
    return {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(blob), "uri": "tri.bin"}],
            "bufferViews": [{"buffer": 0, "byteLength": len(blob)}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}]}


# ------------------------------------------------------------ malformed files

def malformed():
    out = {}

    def tri(edit, **kw):
        g = triangle_doc(**kw)
        doc = g.finish()
        edit(doc)
        return doc

    out["not_gltf.gltf"] = "hello, this is not glTF\n"
    out["not_gltf.txt"] = json.dumps(tri(lambda d: None))
    out["empty.gltf"] = ""
    out["truncated_json.gltf"] = json.dumps(tri(lambda d: None), indent=1)[:200]
    out["no_asset.gltf"] = "{}\n"
    out["bad_version.gltf"] = tri(lambda d: d["asset"].update(version="1.0"))
    out["bufferview_overrun.gltf"] = tri(lambda d: d["bufferViews"][1].update(byteLength=4000))
    out["bufferview_offset_overflow.gltf"] = tri(lambda d: d["bufferViews"][0].update(byteOffset=2**64 - 4))
    out["negative_offset.gltf"] = tri(lambda d: d["bufferViews"][0].update(byteOffset=-4))
    out["accessor_overrun.gltf"] = tri(lambda d: d["accessors"][0].update(count=400))
    out["accessor_count_overflow.gltf"] = tri(lambda d: d["accessors"][0].update(count=2**62))
    out["accessor_offset_overflow.gltf"] = tri(lambda d: d["accessors"][0].update(byteOffset=2**64 - 8))
    out["stride_too_small.gltf"] = tri(lambda d: d["bufferViews"][0].update(byteStride=8))
    out["index_out_of_range.gltf"] = tri(lambda d: d["buffers"][0].update(
        uri=data_uri(base64.b64decode(d["buffers"][0]["uri"].split(",")[1])[:72] + u16(0, 1, 7))))
    out["bad_node_mesh.gltf"] = tri(lambda d: d["nodes"][0].update(mesh=5))
    out["bad_node_camera.gltf"] = tri(lambda d: d["nodes"][0].update(camera=0))
    out["bad_child.gltf"] = tri(lambda d: d["nodes"][0].update(children=[7]))
    out["bad_scene_node.gltf"] = tri(lambda d: d["scenes"][0].update(nodes=[3]))
    out["bad_default_scene.gltf"] = tri(lambda d: d.update(scene=2))
    out["bad_material_ref.gltf"] = tri(lambda d: None, material=3)
    out["bad_accessor_bufferview.gltf"] = tri(lambda d: d["accessors"][0].update(bufferView=9))
    out["bad_bufferview_buffer.gltf"] = tri(lambda d: d["bufferViews"][0].update(buffer=2))
    out["bad_texture_source.gltf"] = tri(lambda d: d.update(textures=[{"source": 4}]))
    out["bad_material_texture.gltf"] = tri(lambda d: d.update(
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 2}}}]), material=0)
    out["bad_light_ref.gltf"] = tri(lambda d: d["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 1}}))
    out["big_integer.gltf"] = tri(lambda d: d["nodes"][0].update(mesh=2**32))
    out["node_cycle.gltf"] = tri(lambda d: d.update(nodes=[{"mesh": 0}, {"children": [2]}, {"children": [1]}]))
    out["self_child.gltf"] = tri(lambda d: d["nodes"][0].update(children=[0]))
    out["two_parents.gltf"] = tri(lambda d: d.update(
        nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}]))
    out["root_with_parent.gltf"] = tri(lambda d: d.update(nodes=[{"children": [1]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}]))
    out["inf_translation.gltf"] = json.dumps(tri(lambda d: d["nodes"][0].update(translation=[1, 0, 0]))).replace(
        '"translation": [1, 0, 0]', '"translation": [1e999, 0, 0]')
    out["inf_roughness.gltf"] = json.dumps(tri(lambda d: d.update(
        materials=[{"pbrMetallicRoughness": {"roughnessFactor": 0.5}}]), material=0)).replace(
        '"roughnessFactor": 0.5', '"roughnessFactor": -1e999')
    out["huge_translation.gltf"] = tri(lambda d: d["nodes"][0].update(translation=[1e300, 0, 0]))
    out["zero_quaternion.gltf"] = tri(lambda d: d["nodes"][0].update(rotation=[0, 0, 0, 0]))
    out["matrix_size.gltf"] = tri(lambda d: d["nodes"][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]))
    nan_blob = f32(0, 0, 0, float("nan"), 0, 0, 0, 1, 0)
    out["nan_position.gltf"] = tri(lambda d: d["buffers"][0].update(
        uri=data_uri(nan_blob + base64.b64decode(d["buffers"][0]["uri"].split(",")[1])[36:])))
    nan_normals = f32(0, 0, 1, float("nan"), 0, 1, 0, 0, 1)
    out["nan_normal.gltf"] = tri(lambda d: d["buffers"][0].update(uri=data_uri(
        (lambda blob: blob[:36] + nan_normals + blob[72:])(base64.b64decode(d["buffers"][0]["uri"].split(",")[1])))))
    out["missing_bin.gltf"] = tri(lambda d: d["buffers"][0].update(uri="does_not_exist.bin"))
    out["bin_size_mismatch.gltf"] = tri(lambda d: d["buffers"][0].update(uri="../tri.bin"))
    out["data_uri_size_mismatch.gltf"] = tri(lambda d: d["buffers"][0].update(byteLength=d["buffers"][0]["byteLength"] + 8))
    out["no_uri_buffer.gltf"] = tri(lambda d: d["buffers"][0].pop("uri"))
    out["zero_length_buffer.gltf"] = tri(lambda d: d["buffers"][0].update(byteLength=0))
    out["unsupported_extension.gltf"] = tri(lambda d: d.update(extensionsRequired=["KHR_texture_basisu"]))
    out["wrong_component_type.gltf"] = tri(lambda d: d["accessors"][0].update(componentType=5123))
    out["wrong_accessor_type.gltf"] = tri(lambda d: d["accessors"][0].update(type="VEC2"))
    out["invalid_component_type.gltf"] = tri(lambda d: d["accessors"][0].update(componentType=5128))
    out["wrong_index_type.gltf"] = tri(lambda d: d["accessors"][2].update(componentType=5120))
    out["count_mismatch.gltf"] = tri(lambda d: d["accessors"][1].update(count=2))
    out["texcoord_not_normalized.gltf"] = tri(lambda d: (
        d["accessors"].append({"bufferView": 2, "componentType": 5121, "count": 3, "type": "VEC2"}),
        d["meshes"][0]["primitives"][0]["attributes"].update(TEXCOORD_0=3)))
    out["bad_mode.gltf"] = tri(lambda d: None, mode=1)
    out["sparse.gltf"] = tri(lambda d: d["accessors"][0].update(sparse={
        "count": 1, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 0}}))
    out["not_multiple_of_3.gltf"] = tri(lambda d: d["accessors"][2].update(count=2))
    out["missing_attributes.gltf"] = tri(lambda d: d["meshes"][0]["primitives"][0].pop("attributes"))
    out["roughness_range.gltf"] = tri(lambda d: d.update(
        materials=[{"pbrMetallicRoughness": {"roughnessFactor": 1.5}}]), material=0)
    out["anisotropy_range.gltf"] = tri(lambda d: d.update(
        materials=[{"extensions": {"KHR_materials_anisotropy": {"anisotropyStrength": 2}}}]), material=0)
    out["base_color_range.gltf"] = tri(lambda d: d.update(
        materials=[{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, -0.5]}}]), material=0)
    out["texcoord2.gltf"] = tri(lambda d: d.update(
        images=[{"uri": data_uri(png_rgb(1, 1, [(1, 2, 3)]), "image/png")}], textures=[{"source": 0}],
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 2}}}]), material=0)
    out["bad_png.gltf"] = tri(lambda d: d.update(
        images=[{"uri": data_uri(b"\x89PNG not really", "image/png")}], textures=[{"source": 0}],
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]), material=0)
    good_png = png_rgb(2, 2, [(1, 2, 3)] * 4)
    out["corrupt_png.gltf"] = tri(lambda d: d.update(
        images=[{"uri": data_uri(good_png[:33] + b"garbage" * 4, "image/png")}], textures=[{"source": 0}]))
    huge_png = good_png[:16] + struct.pack(">II", 100000, 100000) + good_png[24:]
    out["huge_png.gltf"] = tri(lambda d: d.update(
        images=[{"uri": data_uri(huge_png, "image/png")}], textures=[{"source": 0}]))
    # SOI, a 16-byte APP0 segment, then a baseline frame header claiming 60000 x 60000
    huge_jpeg = (b"\xff\xd8" + b"\xff\xe0" + struct.pack(">H", 16) + b"JFIF\0\1\1\0\0\1\0\1\0\0" +
                 b"\xff\xc0" + struct.pack(">HBHHB", 17, 8, 60000, 60000, 3) + b"\1\x11\0\2\x11\1\3\x11\1")
    out["huge_jpeg.gltf"] = tri(lambda d: d.update(
        images=[{"uri": data_uri(huge_jpeg, "image/jpeg")}], textures=[{"source": 0}]))
    out["image_bufferview_overrun.gltf"] = tri(lambda d: (
        d["bufferViews"].append({"buffer": 0, "byteOffset": 64, "byteLength": 100000}),
        d.update(images=[{"bufferView": 3, "mimeType": "image/png"}])))
    out["bad_camera.gltf"] = tri(lambda d: (
        d.update(cameras=[{"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}}]),
        d["nodes"][0].update(camera=0)))
    out["bad_ortho_camera.gltf"] = tri(lambda d: d.update(
        cameras=[{"type": "orthographic", "orthographic": {"xmag": 0, "ymag": 1, "znear": 0, "zfar": 1}}]))
    out["degenerate_camera_node.gltf"] = tri(lambda d: (
        d.update(cameras=[{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}]),
        d["nodes"].append({"camera": 0, "scale": [0, 0, 0]}), d["scenes"][0]["nodes"].append(1)))

    def with_light(light):
        return lambda d: (d.update(extensions={"KHR_lights_punctual": {"lights": [light]}}),
                          d["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 0}}))
    out["bad_light_intensity.gltf"] = tri(with_light({"type": "point", "intensity": -1}))
    out["bad_light_type.gltf"] = tri(with_light({"type": "area"}))
    out["bad_spot_cone.gltf"] = tri(with_light({"type": "spot", "spot": {"innerConeAngle": 0.8, "outerConeAngle": 0.4}}))

    # Compressed geometry: the triangle's bytes are not Draco or meshopt
    # streams, so decoding them must fail cleanly.
    def draco(ext):
        return lambda d: (d["meshes"][0]["primitives"][0].update(extensions={"KHR_draco_mesh_compression": ext}),
                          d.update(extensionsUsed=["KHR_draco_mesh_compression"]))
    out["draco_corrupt.gltf"] = tri(draco({"bufferView": 0, "attributes": {"POSITION": 0}}))
    out["draco_bad_view.gltf"] = tri(draco({"bufferView": 9, "attributes": {"POSITION": 0}}))
    out["draco_unknown_attribute.gltf"] = tri(draco({"bufferView": 0, "attributes": {"TEXCOORD_0": 0}}))

    def meshopt(**ext):
        full = {"buffer": 0, "byteOffset": 0, "byteLength": 8, "byteStride": 12, "count": 3, "mode": "ATTRIBUTES"}
        full.update(ext)
        return lambda d: (d["bufferViews"][0].update(extensions={"EXT_meshopt_compression": full}),
                          d.update(extensionsUsed=["EXT_meshopt_compression"]))
    out["meshopt_corrupt.gltf"] = tri(meshopt())
    out["meshopt_bad_stride.gltf"] = tri(meshopt(byteStride=6, count=6))
    out["meshopt_length_mismatch.gltf"] = tri(meshopt(count=4))
    out["meshopt_bad_mode.gltf"] = tri(meshopt(mode="STRIPS"))
    out["meshopt_placeholder_read.gltf"] = tri(lambda d: (
        d["buffers"].append({"byteLength": 36}), d["bufferViews"][0].update(buffer=1),
        d.update(extensionsUsed=["EXT_meshopt_compression"])))

    def short_positions(d, declare, normal=None):
        blob = base64.b64decode(d["buffers"][0]["uri"].split(",")[1])
        extra = i16(0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\0\0"
        d["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": 18})
        d["buffers"][0].update(uri=data_uri(blob + extra), byteLength=len(blob) + len(extra))
        d["accessors"].append({"bufferView": 3, "componentType": 5122, "count": 3, "type": "VEC3"})
        d["meshes"][0]["primitives"][0]["attributes"][normal or "POSITION"] = 3
        if declare:
            d.update(extensionsUsed=["KHR_mesh_quantization"], extensionsRequired=["KHR_mesh_quantization"])
    out["quantized_undeclared.gltf"] = tri(lambda d: short_positions(d, False))
    out["quantized_unnormalized_normal.gltf"] = tri(lambda d: short_positions(d, True, "NORMAL"))

    deep = {"a": 1}
    for _ in range(80):
        deep = {"a": deep}
    out["deep_extras.gltf"] = tri(lambda d: d["nodes"][0].update(extras=deep))
    return out


def glb(g):
    """The same document as a GLB: JSON chunk, then the buffer as the BIN chunk."""
    doc = g.finish()
    doc["buffers"] = [{"byteLength": len(g.blob)}]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob = g.blob + b"\0" * (-len(g.blob) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def main():
    os.makedirs(BAD, exist_ok=True)
    # Binary seeds (also the fuzzer's): the triangle, and the lit degenerate scene.
    for name, g in (("triangle.glb", triangle_doc()), ("degenerate.glb", None)):
        if g is None:
            g = Gltf()
            doc = degenerate_doc(g)
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(glb(g))
    write(os.path.join(HERE, "hierarchy.gltf"), hierarchy())
    write(os.path.join(HERE, "flat_normals.gltf"), flat_normals())
    write(os.path.join(HERE, "anisotropic.gltf"), anisotropic())
    write(os.path.join(HERE, "lights.gltf"), lights())
    write(os.path.join(HERE, "degenerate.gltf"), degenerate())
    write(os.path.join(HERE, "camera_emissive.gltf"), camera_emissive())
    write(os.path.join(HERE, "textured.gltf"), textured())
    write(os.path.join(HERE, "external_bin.gltf"), external_bin())
    for name, doc in sorted(malformed().items()):
        write(os.path.join(BAD, name), doc)


if __name__ == "__main__":
    main()
