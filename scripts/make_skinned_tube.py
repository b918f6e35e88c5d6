#!/usr/bin/env python3
"""Writes a skinned, animated tube as a GLB: the benchmark's animated mesh (any size), and a
file anyone can bake to try animation.

    make_skinned_tube.py OUT.glb [--triangles N] [--joints J]

The tube stands along +Y, open at both ends, ROWS x SEGMENTS quads (two triangles each, about N
in all). A chain of J joints runs up its axis, each vertex weighted to the two joints around it
(a linear blend along the axis), and one clip, "bend" (2 s, 9 LINEAR keys), swings each joint
about Z out of phase with the one below, so the tube waves like a tail."""
import argparse
import json
import math
import struct
import sys
from pathlib import Path

CLIP_SECONDS = 2.0
KEYS = 9


def tube(triangles, joints):
    segments = max(8, int(round(math.sqrt(triangles / 2.0 / 4.0))))  # about 4 rows a segment's width
    rows = max(2, int(round(triangles / 2.0 / segments)))
    length, radius = 4.0, 0.25
    positions, normals, joint_ids, weights = [], [], [], []
    joint_spacing = length / joints
    for i in range(rows + 1):
        y = length * i / rows
        u = min(y / joint_spacing, joints - 1.0)
        k0 = min(int(math.floor(u)), joints - 1)
        k1 = min(k0 + 1, joints - 1)
        f = u - k0 if k1 != k0 else 0.0
        for j in range(segments):
            a = 2.0 * math.pi * j / segments
            c, s = math.cos(a), math.sin(a)
            positions.append((radius * c, y, radius * s))
            normals.append((c, 0.0, s))
            if k1 == k0 or f == 0.0:
                joint_ids.append((k0, 0, 0, 0))
                weights.append((1.0, 0.0, 0.0, 0.0))
            else:
                joint_ids.append((k0, k1, 0, 0))
                weights.append((1.0 - f, f, 0.0, 0.0))
    indices = []
    for i in range(rows):
        for j in range(segments):
            a = i * segments + j
            b = (i + 1) * segments + j
            c = i * segments + (j + 1) % segments
            d = (i + 1) * segments + (j + 1) % segments
            indices += [a, b, c, c, b, d]  # counter-clockwise seen from outside
    return positions, normals, joint_ids, weights, indices, joint_spacing


def quaternion_z(angle):
    return (0.0, 0.0, math.sin(angle / 2.0), math.cos(angle / 2.0))


def write_glb(path, triangles, joints):
    positions, normals, joint_ids, weights, indices, spacing = tube(triangles, joints)
    blob = bytearray()
    views, accessors = [], []

    def add(data, component, count, kind, target=None, minmax=None):
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        if target:
            views[-1]["target"] = target
        blob.extend(data)
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        if minmax:
            accessor["min"], accessor["max"] = minmax
        accessors.append(accessor)
        return len(accessors) - 1

    flat = lambda rows: [v for row in rows for v in row]
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    position = add(struct.pack("<%df" % (3 * len(positions)), *flat(positions)), 5126, len(positions), "VEC3",
                   34962, (lo, hi))
    normal = add(struct.pack("<%df" % (3 * len(normals)), *flat(normals)), 5126, len(normals), "VEC3", 34962)
    joint = add(struct.pack("<%dH" % (4 * len(joint_ids)), *flat(joint_ids)), 5123, len(joint_ids), "VEC4", 34962)
    weight = add(struct.pack("<%df" % (4 * len(weights)), *flat(weights)), 5126, len(weights), "VEC4", 34962)
    index = add(struct.pack("<%dI" % len(indices), *indices), 5125, len(indices), "SCALAR", 34963)
    # Joint k sits at y = k * spacing: its inverse bind matrix moves it back to the origin.
    inverse_binds = []
    for k in range(joints):
        inverse_binds += [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -k * spacing, 0, 1]
    ibm = add(struct.pack("<%df" % len(inverse_binds), *inverse_binds), 5126, joints, "MAT4")
    times = [CLIP_SECONDS * i / (KEYS - 1) for i in range(KEYS)]
    time = add(struct.pack("<%df" % KEYS, *times), 5126, KEYS, "SCALAR", minmax=([0.0], [CLIP_SECONDS]))

    nodes = [{"name": "tube", "mesh": 0, "skin": 0}]
    samplers, channels = [], []
    for k in range(joints):
        node = {"name": "joint%d" % k, "translation": [0.0, 0.0 if k == 0 else spacing, 0.0]}
        if k + 1 < joints:
            node["children"] = [k + 2]
        nodes.append(node)
        rotations = []
        for t in times:
            rotations += quaternion_z(0.35 * math.sin(2.0 * math.pi * t / CLIP_SECONDS + 0.6 * k) if k > 0 else 0.0)
        output = add(struct.pack("<%df" % len(rotations), *rotations), 5126, KEYS, "VEC4")
        samplers.append({"input": time, "output": output, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": k + 1, "path": "rotation"}})

    gltf = {
        "asset": {"version": "2.0", "generator": "inkfin make_skinned_tube.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": position, "NORMAL": normal, "JOINTS_0": joint,
                                                   "WEIGHTS_0": weight}, "indices": index}]}],
        "skins": [{"joints": list(range(1, joints + 1)), "inverseBindMatrices": ibm, "skeleton": 1}],
        "animations": [{"name": "bend", "samplers": samplers, "channels": channels}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": views,
        "accessors": accessors,
    }
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * ((4 - len(text) % 4) % 4)
    while len(blob) % 4:
        blob.append(0)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(blob)))
        out.write(struct.pack("<I4s", len(text), b"JSON") + text)
        out.write(struct.pack("<I4s", len(blob), b"BIN\0") + bytes(blob))
    return len(indices) // 3


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--triangles", type=int, default=100_000)
    parser.add_argument("--joints", type=int, default=8)
    args = parser.parse_args()
    if args.triangles < 64 or args.joints < 2 or args.joints > 256:
        sys.exit("make_skinned_tube: --triangles must be at least 64 and --joints from 2 to 256")
    count = write_glb(args.out, args.triangles, args.joints)
    print("make_skinned_tube: %s: %d triangles, %d joints, clip 'bend' %.0f s" % (args.out, count, args.joints,
                                                                                CLIP_SECONDS))


if __name__ == "__main__":
    main()
