#!/usr/bin/env python3
"""`rrsim model` on the desk of the paper's Fig. 2: the report, and the obstacle list it writes
loaded back into the desk scene in place of the mesh (the scene loader validates every primitive:
openings inside their walls and apart, positive sizes)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import yaml


def run(args, rrsim):
    return subprocess.run([rrsim] + args, capture_output=True, text=True, timeout=120)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--scene", required=True)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    out = os.path.join(tmp, "models", "desk_model.yaml")
    failures = []

    pictures = os.path.join(tmp, "pictures")
    done = run(["model", args.mesh, "--scale", "0.001", "--out", out, "--json", "--render", pictures], args.rrsim)
    if done.returncode != 0:
        print(done.stdout, done.stderr)
        return 1
    report = json.loads(done.stdout)
    objects = {o["name"]: o for o in report["objects"]}
    if sorted(objects) != ["books", "desk", "glue_stick", "stapler"]:
        failures.append("objects: %s" % sorted(objects))
    for name, o in objects.items():
        if o["coverage"] != 1.0 or o["worst_outside"] > 1e-4:
            failures.append("%s: coverage %s, worst %s" % (name, o["coverage"], o["worst_outside"]))
    books = objects.get("books", {}).get("primitives", [])
    if len(books) != 1 or books[0]["type"] != "wall" or len(books[0]["openings"]) != 1 \
            or books[0]["openings"][0]["type"] != "gap" or abs(books[0]["openings"][0]["width"] - 0.08) > 1e-9:
        failures.append("books: %s" % books)
    glue = objects.get("glue_stick", {}).get("primitives", [])
    if len(glue) != 1 or glue[0]["type"] != "pillar" or abs(glue[0]["radius"] - 0.0125) > 1e-4:
        failures.append("glue stick: %s" % glue)

    # --render draws the model sheet (its pixels are asserted by tests/export/render_model_test.cpp).
    sheet = os.path.join(pictures, "model.png")
    if not os.path.isfile(sheet):
        failures.append("--render wrote no %s" % sheet)
    else:
        with open(sheet, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                failures.append("%s is not a PNG file" % sheet)
    bad_view = run(["model", args.mesh, "--scale", "0.001", "--render", pictures, "--view", "back"], args.rrsim)
    if bad_view.returncode != 2 or "--view" not in bad_view.stderr:
        failures.append("--view back: exit %d, %s" % (bad_view.returncode, bad_view.stderr.strip()))

    # The written list replaces the mesh obstacle of the desk scene.
    with open(args.scene) as f:
        scene = yaml.safe_load(f)
    with open(out) as f:
        listed = yaml.safe_load(f)
    names = [o["name"] for o in listed["obstacles"]]
    primitives = sum(len(o["primitives"]) for o in report["objects"])
    if len(names) != primitives or len(set(names)) != len(names):
        failures.append("obstacle names %s for %d primitives" % (names, primitives))
    scene["obstacles"] = listed["obstacles"]
    modeled = os.path.join(tmp, "desk_modeled.yaml")
    with open(modeled, "w") as f:
        yaml.safe_dump(scene, f)
    check = run(["check", modeled, "--json"], args.rrsim)
    if check.returncode not in (0, 1):
        failures.append("rrsim check of the modeled scene: %d %s" % (check.returncode, check.stderr.strip()))
    elif str(primitives) not in check.stdout:
        failures.append("rrsim check does not list %d obstacles: %s" % (primitives, check.stdout[:400]))

    # Bad input: one line, exit 2.
    for bad, expected in ([["model", os.path.join(tmp, "missing.obj")], "missing.obj"],
                          [["model", args.mesh, "--scale", "-1"], "--scale"],
                          [["model", args.mesh, "--out", os.path.join(modeled, "x.yaml")], "x.yaml"]):
        r = run(bad, args.rrsim)
        lines = r.stderr.strip().splitlines()
        if r.returncode != 2 or len(lines) != 1 or expected not in lines[0]:
            failures.append("%s: exit %d, stderr %r" % (bad, r.returncode, r.stderr))

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("ok: %d primitives, scene check exit %d" % (primitives, check.returncode))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
