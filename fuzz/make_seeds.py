#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/corpus/ from the repository's own inputs:
the example motion (cut short), the shipped layouts and templates, and
small hand-made files of the other formats (as tests/motion/format_fixtures.h
makes them). Run from the repository root; the output is committed, so the
seeds are the same on every machine."""
import base64, io, json, os, struct, zipfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out = os.path.join(root, "fuzz", "corpus")

def put(target, name, data):
    os.makedirs(os.path.join(out, target), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(out, target, name), "wb") as f:
        f.write(data)

# BVH: the example's hierarchy and its first 20 frames; a two-joint file.
lines = open(os.path.join(root, "examples", "walk_and_wave.bvh")).read().split("\n")
m = lines.index("MOTION")
head = lines[: m + 1] + ["Frames: 20", lines[m + 2]] + lines[m + 3 : m + 23]
walk = "\n".join(head) + "\n"
small = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation Yrotation\n  JOINT Chest\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 "
         "Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\n"
         "MOTION\nFrames: 2\nFrame Time: 0.033333\n0 0 0 0 0 0 0 0 0\n1 0 0 0 0 0 0 90 0\n")
for t in ("bvh", "comic"):
    put(t, "walk20.bvh", walk)
    put(t, "two_joints.bvh", small)

# Layouts and templates as shipped.
for kind in ("layouts", "templates"):
    target = "layout" if kind == "layouts" else "template"
    for name in sorted(os.listdir(os.path.join(root, kind))):
        if name.endswith(".xml"):
            put(target, name, open(os.path.join(root, kind, name), "rb").read())

# Lengths and page sizes.
for i, text in enumerate(["210mm", "8.5in x 11in", "612pt", "A4-landscape", "comic", "24px",
                          "29.7cm", "1e3mmx2e2mm", "letter", "0.5 in"]):
    put("length", "seed%d" % i, text)

# .npy: 2 frames of a 3-joint chain, float32 and float64.
def npy(shape, values, descr="<f4"):
    header = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shape)
    while (10 + len(header) + 1) % 64:
        header += " "
    header += "\n"
    fmt = "<%d%s" % (len(values), "d" if descr == "<f8" else "f")
    return (b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode()
            + struct.pack(fmt, *values))
chain = []
for f in range(2):
    for j in range(3):
        chain += [0.1 * f, float(j), 0.0]
put("npy", "chain_f4.npy", npy("(2, 3, 3)", chain))
put("npy", "chain_f8.npy", npy("(2, 3, 3)", chain, "<f8"))
for name, compression in (("stored.npz", zipfile.ZIP_STORED), ("deflated.npz", zipfile.ZIP_DEFLATED)):
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression) as z:
        z.writestr("walk.npy", npy("(2, 3, 3)", chain))
    put("npz", name, buf.getvalue())

# Poses JSON (what `dyncomic poses --format json` writes) and skeleton JSON.
poses = {"frame_time": 0.05, "joints": ["root", "middle", "End Site"], "parents": [-1, 0, 1],
         "positions": [[[0.1 * f, float(j), 0.0] for j in range(3)] for f in range(3)],
         "frames": [0, 1, 2], "up_axis": "y", "space": "file"}
put("poses_json", "chain.json", json.dumps(poses))
put("skeleton_json", "chain.json", json.dumps({"joints": ["root", "middle", "tip"],
                                               "parents": [-1, 0, 1], "fps": 20, "up": "y"}))

# glTF 2.0: three nodes in a chain, one animation translating the root
# (buffer inline as a data URI, so one file is the whole input).
times = struct.pack("<2f", 0.0, 1.0)
moves = struct.pack("<6f", 0, 0, 0, 1, 0, 0)
blob = times + moves
gltf = {
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "root", "children": [1]}, {"name": "middle", "translation": [0, 1, 0],
              "children": [2]}, {"name": "tip", "translation": [0, 1, 0]}],
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8},
                    {"buffer": 0, "byteOffset": 8, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR",
                   "min": [0.0], "max": [1.0]},
                  {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
    "animations": [{"name": "move", "samplers": [{"input": 0, "output": 1}],
                    "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}],
}
# The target's first byte picks the format: 0 glTF, 2 FBX, 3 Collada.
put("assimp", "chain.gltf", b"\x00" + json.dumps(gltf).encode())
dae = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit meter="1"/><up_axis>Y_UP</up_axis></asset>
<library_visual_scenes><visual_scene id="s">
<node id="root" name="root" type="JOINT"><translate>0 0 0</translate>
<node id="middle" name="middle" type="JOINT"><translate>0 1 0</translate>
<node id="tip" name="tip" type="JOINT"><translate>0 1 0</translate></node></node></node>
</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>
"""
put("assimp", "chain.dae", b"\x03" + dae.encode())

# Caption tracks: the notes target's first byte picks the format (even
# WebVTT, odd SubRip).
vtt = ("WEBVTT\n\nNOTE a comment\n\n1\n00:00:00.000 --> 00:00:01.500 align:start\n"
       "Hips forward <b>fast</b>\n\n00:01.500 --> 00:03.000\nturn &amp; wave\nsecond line\n")
srt = ("1\n00:00:00,000 --> 00:00:01,500\nHips forward\n\n2\n00:00:01,500 --> 00:00:03,000\n"
       "<i>turn</i> and wave\n")
put("notes", "track.vtt", b"\x00" + vtt.encode())
put("notes", "track.srt", b"\x01" + srt.encode())

# Catalog manifests.
put("manifest", "library.csv", 'path,title,description,tags,performer\n'
    'walk.bvh,Walk,"A walk, then a wave",walk;wave,A\n'
    '"sub/kick ""fast"".bvh",Kick,,kick,B\n')
put("manifest", "path_only.csv", "path\r\na.bvh\r\nb.npy\r\n")

# --cut specifications and plan files.
put("cut", "spec.txt", "0-120,121-300,301-779")
put("cut", "plan.txt", "# dyncomic plan\n0-120 # first\n121-300\n\n301-779\n")
