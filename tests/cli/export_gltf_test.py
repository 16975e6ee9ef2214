#!/usr/bin/python3
"""rrsim export --gltf as a user runs it: a .glb at the first solution of `rrsim solve`, a .gltf
(with the .bin it names) animated along `rrsim plan`'s path, both read back by rrsim's own mesh
import (rrsim_mesh_probe); and the refusals: no output asked for, a path file that is not a
path, --solutions with --path, each exit 2 with one line naming the problem."""

import argparse
import json
import os
import subprocess
import sys
import tempfile


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rrsim", required=True)
    parser.add_argument("--probe", required=True)
    parser.add_argument("--scene", required=True)
    args = parser.parse_args()
    failures = []

    def expect(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        sol = os.path.join(tmp, "sol.json")
        path = os.path.join(tmp, "path.json")
        r = run([args.rrsim, "solve", args.scene, "--json", sol])
        expect(r.returncode == 0, f"solve: exit {r.returncode}: {r.stderr}")
        r = run([args.rrsim, "plan", args.scene, "--json", path])
        expect(r.returncode == 0, f"plan: exit {r.returncode}: {r.stderr}")
        waypoints = len(json.load(open(path))["waypoints"]) if os.path.exists(path) else 0

        glb = os.path.join(tmp, "out", "scene.glb")
        r = run([args.rrsim, "export", args.scene, "--gltf", glb, "--solutions", sol])
        expect(r.returncode == 0 and os.path.exists(glb), f"export glb: exit {r.returncode}: {r.stderr}")
        with open(glb, "rb") as f:
            expect(f.read(4) == b"glTF", "the .glb does not start with the glTF magic")

        gltf = os.path.join(tmp, "out", "anim.gltf")
        r = run([args.rrsim, "export", args.scene, "--gltf", gltf, "--path", path])
        expect(r.returncode == 0, f"export gltf: exit {r.returncode}: {r.stderr}")
        expect(f"animation of {waypoints} waypoints" in r.stdout, f"export gltf says: {r.stdout!r}")
        doc = json.load(open(gltf))
        for b in doc["buffers"]:
            expect(os.path.exists(os.path.join(tmp, "out", b["uri"])), f"buffer {b['uri']} missing")
        anim = doc.get("animations", [])
        expect(len(anim) == 1, f"{len(anim)} animations")
        if anim:
            rotations = [c for c in anim[0]["channels"] if c["target"]["path"] == "rotation"]
            expect(len(rotations) >= 1, "no rotation channel")
            for c in rotations:
                count = doc["accessors"][anim[0]["samplers"][c["sampler"]]["input"]]["count"]
                expect(count == waypoints, f"rotation channel with {count} keys for {waypoints} waypoints")

        for f in (glb, gltf):
            r = run([args.probe, f])
            expect(r.returncode == 0 and "imported" in r.stdout, f"probe {f}: exit {r.returncode}: {r.stderr}")
            expect("warning" not in r.stdout, f"probe {f} warns: {r.stdout}")

        bad = [
            ([args.rrsim, "export", args.scene], "--gltf"),
            ([args.rrsim, "export", args.scene, "--gltf", gltf, "--path", sol], "sol.json"),
            ([args.rrsim, "export", args.scene, "--gltf", gltf, "--path", path, "--solutions", sol], "--solutions"),
            ([args.rrsim, "export", args.scene, "--urdf", os.path.join(tmp, "r.urdf"), "--path", path], "--gltf"),
        ]
        for cmd, text in bad:
            r = run(cmd)
            err = r.stderr.strip()
            expect(r.returncode == 2, f"{cmd[2:]}: exit {r.returncode}, expected 2")
            expect(text in err, f"{cmd[2:]}: error does not name {text}: {err!r}")

    for f in failures:
        print("FAIL:", f)
    print(f"export_gltf_test: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
