#!/usr/bin/env python3
"""Writes tetrahedron.gltf with its geometry in an external tetrahedron.bin (the case where a
build must re-bake when the .bin changes): 4 vertices, 4 triangles, 6 edges."""
import json
import struct
import sys

folder = sys.argv[1]
positions = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
triangles = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]  # outward
indices = b"".join(struct.pack("<3H", *t) for t in triangles)  # 24 bytes
points = b"".join(struct.pack("<3f", *p) for p in positions)   # 48 bytes, 4-aligned after 24
with open(f"{folder}/tetrahedron.bin", "wb") as out:
    out.write(indices + points)
gltf = {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
    "buffers": [{"uri": "tetrahedron.bin", "byteLength": len(indices) + len(points)}],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": len(indices), "target": 34963},
        {"buffer": 0, "byteOffset": len(indices), "byteLength": len(points), "target": 34962},
    ],
    "accessors": [
        {"bufferView": 0, "componentType": 5123, "count": 12, "type": "SCALAR"},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, -1], "max": [1, 1, 1]},
    ],
}
with open(f"{folder}/tetrahedron.gltf", "w") as out:
    json.dump(gltf, out)
