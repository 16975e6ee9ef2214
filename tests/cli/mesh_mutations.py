#!/usr/bin/python3
"""Mutated mesh files never crash or hang the import: a cube written in several formats (ASCII
and binary STL, OBJ, PLY, OFF, Collada, and the .glb and .gltf of `rrsim export`) is mutated
at random (bytes replaced, cut out, inserted, the file cut short; fixed seed), and every mutant
must be imported (exit 0) or refused with one line (exit 2) by rrsim_mesh_probe within the time
limit. Such mutants found the PLY and Collada inputs that send assimp 5.2.5 into endless loops."""

import argparse
import concurrent.futures
import os
import random
import struct
import subprocess
import sys
import tempfile

CORNERS = [(x, y, z) for z in (0, 3) for y in (0, 2) for x in (0, 1)]
FACES = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
         (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def seeds(folder, rrsim, scene):
    v = lambda i: " ".join(str(c) for c in CORNERS[i])
    files = {}
    files["a.stl"] = ("solid cube\n" + "".join(
        "facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {v(i)}\n" for i in f) + "endloop\nendfacet\n"
        for f in FACES) + "endsolid cube\n").encode()
    binary = bytearray(b" " * 80) + struct.pack("<I", len(FACES))
    for f in FACES:
        binary += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *CORNERS[i]) for i in f) + b"\0\0"
    files["b.stl"] = bytes(binary)
    files["c.obj"] = ("o cube\n" + "".join(f"v {v(i)}\n" for i in range(8)) +
                      "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in FACES)).encode()
    files["d.ply"] = ("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n" +
                      "".join(f"{v(i)}\n" for i in range(8)) +
                      "".join("3 " + " ".join(map(str, f)) + "\n" for f in FACES)).encode()
    files["e.off"] = ("OFF\n8 12 0\n" + "".join(f"{v(i)}\n" for i in range(8)) +
                      "".join("3 " + " ".join(map(str, f)) + "\n" for f in FACES)).encode()
    files["f.dae"] = ('<?xml version="1.0"?>\n<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" '
                      'version="1.4.1"><asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset>\n'
                      '<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="a" count="24">' +
                      " ".join(v(i) for i in range(8)) +
                      '</float_array><technique_common><accessor source="#a" count="8" stride="3">'
                      '<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
                      '</accessor></technique_common></source><vertices id="v"><input semantic="POSITION" '
                      'source="#p"/></vertices><triangles count="12"><input semantic="VERTEX" source="#v" '
                      'offset="0"/><p>' + " ".join(" ".join(map(str, f)) for f in FACES) +
                      '</p></triangles></mesh></geometry></library_geometries>\n<library_visual_scenes>'
                      '<visual_scene id="s"><node id="cube"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>'
                      '<instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>'
                      '<scene><instance_visual_scene url="#s"/></scene></COLLADA>\n').encode()
    out = {}
    for name, data in files.items():
        path = os.path.join(folder, "seed_" + name)
        open(path, "wb").write(data)
        out[path] = data
    for name in ("g.glb", "h.gltf"):
        path = os.path.join(folder, "seed_" + name)
        subprocess.run([rrsim, "export", scene, "--gltf", path], check=True, capture_output=True)
        out[path] = open(path, "rb").read()
    return out


def mutate(rnd, data):
    data = bytearray(data)
    for _ in range(rnd.choice([1, 2, 4, 16])):
        if not data:
            break
        op, i = rnd.random(), rnd.randrange(len(data))
        if op < 0.5:
            data[i] = rnd.randrange(256)
        elif op < 0.7:
            del data[i:i + rnd.randrange(1, 64)]
        elif op < 0.85:
            data[i:i] = rnd.choice([b"0", b"9", b"-", b" ", b"\n", b"e99", b"99999999999", b"\xff\xff\xff\x7f"])
        else:
            del data[i:]
    return bytes(data)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--probe", required=True)
    parser.add_argument("--rrsim", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--count", type=int, default=1500)
    parser.add_argument("--seed", type=int, default=31)
    parser.add_argument("--timeout", type=float, default=30.0)
    args = parser.parse_args()
    rnd = random.Random(args.seed)
    with tempfile.TemporaryDirectory() as tmp:
        pool = seeds(tmp, args.rrsim, args.scene)
        cases = []
        for k in range(args.count):
            path, data = rnd.choice(sorted(pool.items()))
            name = os.path.join(tmp, f"case{k:05d}{os.path.splitext(path)[1]}")
            open(name, "wb").write(mutate(rnd, data))
            cases.append(name)

        def run(path):
            try:
                r = subprocess.run([args.probe, path], capture_output=True, timeout=args.timeout)
            except subprocess.TimeoutExpired:
                return "hang", path, ""
            err = r.stderr.decode("utf-8", "replace").strip()
            if r.returncode < 0:
                return "crash", path, f"signal {-r.returncode}"
            if r.returncode == 0:
                return "imported", path, ""
            if r.returncode == 2 and err and err.split("\n")[-1].startswith(path + ": "):
                return "refused", path, ""
            return "bad-exit", path, f"exit {r.returncode}: {err!r}"

        counts, failures = {}, []
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as ex:
            for outcome, path, detail in ex.map(run, cases):
                counts[outcome] = counts.get(outcome, 0) + 1
                if outcome not in ("imported", "refused"):
                    failures.append((outcome, path, detail, open(path, "rb").read()[:300]))
        for outcome, path, detail, head in failures:
            print(f"{outcome}: {os.path.basename(path)} {detail}\n  starts {head!r}")
        print(f"mesh_mutations: {args.count} mutants (seed {args.seed}): " +
              ", ".join(f"{k} {counts.get(k, 0)}" for k in ("imported", "refused", "crash", "hang", "bad-exit")))
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
