#!/usr/bin/env python3
"""Runs `rrsim plan` on a scene and checks the path it writes with rrcheck.py --path."""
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
    ap.add_argument("--allow-no-path", action="store_true",
                    help="a scene rrsim cannot plan yet: then exit 1 saying 'no path' and no file written also pass")
    ap.add_argument("--events-optional", action="store_true",
                    help="the path may cross no wall (the desk's goal lies beside the books, not between them)")
    ap.add_argument("plan_args", nargs="*")
    args = ap.parse_args()
    folder = tempfile.mkdtemp()
    out, csv = os.path.join(folder, "path.json"), os.path.join(folder, "path.csv")
    run = subprocess.run([args.rrsim, "plan", args.scene, "--json", out, "--csv", csv] + args.plan_args,
                         capture_output=True, text=True)
    print(run.stdout.strip())
    if args.allow_no_path and run.returncode == 1 and ": no path: " in run.stderr:
        written = [f for f in (out, csv) if os.path.exists(f)]
        print("no path, as allowed: %s%s" % (run.stderr.strip().splitlines()[-1], "; but wrote %s" % written if written else ""))
        return 1 if written else 0
    if run.returncode != 0:
        print("rrsim plan exited %d: %s" % (run.returncode, run.stderr.strip()))
        return 1
    with open(out) as f:
        doc = json.load(f)
    if doc.get("format") != "rrsim-path/1" or len(doc["waypoints"]) < 2 or (not doc["events"] and not args.events_optional):
        print("path file malformed")
        return 1
    times = [w["t"] for w in doc["waypoints"]]
    if times[0] != 0.0 or any(b < a for a, b in zip(times, times[1:])):
        print("time stamps not non-decreasing from 0")
        return 1
    with open(csv) as f:
        rows = f.read().splitlines()
    if len(rows) != len(doc["waypoints"]) + 1 or not rows[0].startswith("t,q1,"):
        print("csv malformed: %d rows for %d waypoints" % (len(rows), len(doc["waypoints"])))
        return 1
    if os.environ.get("RRSIM_TESTS_SKIP_CHECKER"):
        # scripts/sanitize.sh: the plan ran under the sanitizers; the Release suite checks its path.
        print("rrcheck left out (RRSIM_TESTS_SKIP_CHECKER): %d waypoints written" % len(doc["waypoints"]))
        return 0
    check = subprocess.run([args.python, args.rrcheck, args.scene, "--path", out], capture_output=True, text=True)
    print(check.stdout.strip())
    if check.returncode == 0 and "OK" not in check.stdout.splitlines()[-1]:
        return 1
    return check.returncode


if __name__ == "__main__":
    sys.exit(main())
