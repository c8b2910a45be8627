#!/usr/bin/env python3
"""Writes the binary and base64 test models of tests/assets_test.cpp (the text models beside
this script are written by hand). Run it from anywhere; it writes next to itself:

  rgby.png            2x2 RGBA: red top left, green top right, blue bottom left, yellow bottom right
  quad.gltf           a textured quad, buffer as a data URI, image rgby.png as an external file
  quad_embedded.gltf  the same with the image as a data URI too
  quad.glb            the same as binary glTF, the image in a buffer view
  hierarchy.gltf      the quad under nested and mirroring node transforms, no texture, no UVs
  bend.gltf           a skinned bar along +X (two joints, weights blending across the middle)
                      with a 1 s clip "bend" turning the child joint 0..90 degrees about +Z
                      (also drawn by tests/render_scene_test.cpp)
  bend_unweighted.gltf
                      the same with one vertex, (0.25, 0.25, 0), of no weight
  bend_zero_rotation.gltf
                      the same with a rotation key (0, 0, 0, 0), which is no rotation
"""
import base64, json, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def png(width, height, rows):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    raw = b"".join(b"\0" + bytes(row) for row in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


RGBY = png(2, 2, [[255, 0, 0, 255, 0, 255, 0, 255], [0, 0, 255, 255, 255, 255, 0, 255]])

# The quad in the XY plane facing +Z, counter-clockwise; glTF UVs have v = 0 at the top.
POSITIONS = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
NORMALS = [(0, 0, 1)] * 4
UVS = [(0, 1), (1, 1), (1, 0), (0, 0)]
INDICES = [0, 1, 2, 0, 2, 3]


def geometry(with_uvs):
    blob = b"".join(struct.pack("<3f", *p) for p in POSITIONS)
    blob += b"".join(struct.pack("<3f", *n) for n in NORMALS)
    if with_uvs:
        blob += b"".join(struct.pack("<2f", *t) for t in UVS)
    blob += struct.pack("<6H", *INDICES) + b"\0\0"
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
             {"buffer": 0, "byteOffset": 48, "byteLength": 48}]
    offset = 96
    attributes = {"POSITION": 0, "NORMAL": 1}
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"}]
    if with_uvs:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": 32})
        attributes["TEXCOORD_0"] = len(accessors)
        accessors.append({"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"})
        offset += 32
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": 12})
    accessors.append({"bufferView": len(views) - 1, "componentType": 5123, "count": 6,
                      "type": "SCALAR"})
    return blob, views, accessors, attributes, len(accessors) - 1


def document(with_uvs, image, material):
    blob, views, accessors, attributes, indices = geometry(with_uvs)
    doc = {"asset": {"version": "2.0"},
           "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "quad", "mesh": 0}],
           "meshes": [{"primitives": [{"attributes": attributes, "indices": indices,
                                       "material": 0}]}],
           "materials": [material],
           "buffers": [{"byteLength": len(blob)}], "bufferViews": views, "accessors": accessors}
    if image is not None:
        doc["images"] = [image]
        doc["samplers"] = [{"magFilter": 9728, "minFilter": 9728}]
        doc["textures"] = [{"source": 0, "sampler": 0}]
    return doc, blob


TEXTURED = {"name": "rgby", "pbrMetallicRoughness": {
    "baseColorFactor": [0.8, 0.6, 0.4, 1.0], "baseColorTexture": {"index": 0}}}


def data_uri(kind, data):
    return "data:" + kind + ";base64," + base64.b64encode(data).decode()


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def write_json(name, doc):
    write(name, (json.dumps(doc, indent=1) + "\n").encode())


def main():
    write("rgby.png", RGBY)

    doc, blob = document(True, {"uri": "rgby.png"}, TEXTURED)
    doc["buffers"][0]["uri"] = data_uri("application/octet-stream", blob)
    write_json("quad.gltf", doc)

    doc, blob = document(True, {"uri": data_uri("image/png", RGBY)}, TEXTURED)
    doc["buffers"][0]["uri"] = data_uri("application/octet-stream", blob)
    write_json("quad_embedded.gltf", doc)

    doc, blob = document(True, {"bufferView": 0, "mimeType": "image/png"}, TEXTURED)
    image_view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(RGBY)}
    # The image goes after the geometry: shift every view index by one for the image view 0.
    for accessor in doc["accessors"]:
        accessor["bufferView"] += 1
    doc["bufferViews"].insert(0, image_view)
    blob += RGBY + b"\0" * (-len(RGBY) % 4)
    doc["buffers"][0]["byteLength"] = len(blob)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    glb = (struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob)) +
           struct.pack("<II", len(text), 0x4E4F534A) + text +
           struct.pack("<II", len(blob), 0x004E4942) + blob)
    write("quad.glb", glb)

    plain = {"name": "orange", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.5, 0.0, 1.0]}}
    doc, blob = document(False, None, plain)
    doc["buffers"][0]["uri"] = data_uri("application/octet-stream", blob)
    s = 0.5 ** 0.5
    doc["scenes"] = [{"nodes": [0, 3]}]
    doc["nodes"] = [
        {"name": "parent", "translation": [2, 0, 0], "scale": [2, 2, 2], "children": [1, 2]},
        {"name": "childA", "mesh": 0},
        {"name": "childB", "translation": [0, 0, 1], "rotation": [0, s, 0, s], "mesh": 0},
        {"name": "mirrored", "translation": [0, 5, 0], "scale": [-1, 1, 1], "mesh": 0}]
    write_json("hierarchy.gltf", doc)

    write_json("bend.gltf", bend_document())
    write_json("bend_unweighted.gltf", bend_document(unweighted=True))
    write_json("bend_zero_rotation.gltf", bend_document(zero_rotation=True))


# bend.gltf: a strip in the XY plane facing +Z, from x = 0 to x = 2, y = -0.25..0.25, in
# BEND_SEGMENTS segments. Joint 0 ("root") sits at the origin, joint 1 ("child") at x = 1;
# the child's weight rises linearly from 0 at x = 0.5 to 1 at x = 1.5.
BEND_SEGMENTS = 8


def bend_document(unweighted=False, zero_rotation=False):
    columns = BEND_SEGMENTS + 1
    positions, uvs, joints, weights = [], [], [], []
    for i in range(columns):
        x = 2.0 * i / BEND_SEGMENTS
        child = min(1.0, max(0.0, x - 0.5))
        for y in (-0.25, 0.25):
            positions.append((x, y, 0))
            uvs.append((x / 2, 0.5 - y))
            joints.append((0, 1, 0, 0))
            weights.append((1 - child, child, 0, 0))
    if unweighted:
        weights[3] = (0, 0, 0, 0)
    indices = []
    for i in range(BEND_SEGMENTS):
        a, b, c, d = 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1
        indices += [a, b, c, a, c, d]
    count = len(positions)
    s = 0.5 ** 0.5
    inverse_binds = [(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1),   # root at the origin
                     (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1)]  # child at x = 1
    parts = [  # (data, accessor) in buffer order; every part is a multiple of 4 bytes
        (b"".join(struct.pack("<3f", *p) for p in positions),
         {"componentType": 5126, "count": count, "type": "VEC3", "min": [0, -0.25, 0],
          "max": [2, 0.25, 0]}),
        (b"".join(struct.pack("<3f", 0, 0, 1) for _ in positions),
         {"componentType": 5126, "count": count, "type": "VEC3"}),
        (b"".join(struct.pack("<2f", *t) for t in uvs),
         {"componentType": 5126, "count": count, "type": "VEC2"}),
        (b"".join(struct.pack("<4B", *j) for j in joints),
         {"componentType": 5121, "count": count, "type": "VEC4"}),
        (b"".join(struct.pack("<4f", *w) for w in weights),
         {"componentType": 5126, "count": count, "type": "VEC4"}),
        (struct.pack("<%dH" % len(indices), *indices) + b"\0" * (len(indices) % 2 * 2),
         {"componentType": 5123, "count": len(indices), "type": "SCALAR"}),
        (b"".join(struct.pack("<16f", *m) for m in inverse_binds),
         {"componentType": 5126, "count": 2, "type": "MAT4"}),
        (struct.pack("<2f", 0, 1),
         {"componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]}),
        (struct.pack("<8f", 0, 0, 0, 0 if zero_rotation else 1, 0, 0, s, s),
         {"componentType": 5126, "count": 2, "type": "VEC4"}),
    ]
    blob, views, accessors = b"", [], []
    for data, accessor in parts:
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        accessor["bufferView"] = len(views) - 1
        accessors.append(accessor)
        blob += data
    doc = {"asset": {"version": "2.0"},
           "scene": 0, "scenes": [{"nodes": [0, 1]}],
           "nodes": [{"name": "bar", "mesh": 0, "skin": 0},
                     {"name": "root", "children": [2]},
                     {"name": "child", "translation": [1, 0, 0]}],
           "meshes": [{"name": "bar", "primitives": [{
               "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "JOINTS_0": 3,
                              "WEIGHTS_0": 4},
               "indices": 5, "material": 0}]}],
           "skins": [{"inverseBindMatrices": 6, "joints": [1, 2], "skeleton": 1}],
           "animations": [{"name": "bend",
                           "samplers": [{"input": 7, "output": 8, "interpolation": "LINEAR"}],
                           "channels": [{"sampler": 0,
                                         "target": {"node": 2, "path": "rotation"}}]}],
           "materials": [{"name": "grey",
                          "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1.0]}}],
           "buffers": [{"byteLength": len(blob),
                        "uri": data_uri("application/octet-stream", blob)}],
           "bufferViews": views, "accessors": accessors}
    return doc


main()
