#!/usr/bin/env python3
"""Runs `rrsim solve` on a scene and checks every solution it writes with rrcheck.py."""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--rrcheck", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("solve_args", nargs="*")
    args = ap.parse_args()
    out = os.path.join(tempfile.mkdtemp(), "solutions.json")
    run = subprocess.run([args.rrsim, "solve", args.scene, "--json", out] + args.solve_args,
                         capture_output=True, text=True)
    print(run.stdout.strip())
    if run.returncode != 0:
        print("rrsim solve exited %d: %s" % (run.returncode, run.stderr.strip()))
        return 1
    with open(out) as f:
        doc = json.load(f)
    if doc.get("format") != "rrsim-solutions/1" or not doc["solutions"] or doc["stats"]["solve_us"] <= 0:
        print("solutions file malformed")
        return 1
    check = subprocess.run([args.python, args.rrcheck, args.scene, "--solutions", out], capture_output=True, text=True)
    print(check.stdout.strip())
    return check.returncode


if __name__ == "__main__":
    sys.exit(main())
