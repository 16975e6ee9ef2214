#!/usr/bin/env python3
"""Checks that `rrsim check --q` and the independent checker rrcheck.py agree.

For the given configuration (and, with --perturb N, N random perturbations of it)
both tools judge validity and report the clearance to the obstacles; they must
give the same verdict and, where rrcheck's wall distance is exact (clearance
below 0.06 m), the same clearance to 1e-6 m. Exit 0 when they agree.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys


def rrsim_check(rrsim, scene, q_deg):
    run = subprocess.run([rrsim, "check", scene, "--json", "--q", ",".join("%.12g" % v for v in q_deg)],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):
        sys.exit("rrsim check failed with %d: %s" % (run.returncode, run.stderr.strip()))
    report = json.loads(run.stdout)["configuration"]
    if report["valid"] != (run.returncode == 0):
        sys.exit("rrsim check: exit status %d does not match valid=%s" % (run.returncode, report["valid"]))
    return report


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--rrcheck", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--q", required=True, help="degrees, comma separated")
    ap.add_argument("--expect-valid", action="store_true")
    ap.add_argument("--perturb", type=int, default=0, help="also check N random perturbations")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    sys.path.insert(0, os.path.dirname(os.path.abspath(args.rrcheck)))
    import rrcheck  # the independent checker, imported for its verdict and clearance

    scene = rrcheck.Scene(args.scene)
    base = [float(v) for v in args.q.split(",")]
    configs = [base]
    rng = random.Random(args.seed)
    for _ in range(args.perturb):
        configs.append([v + rng.gauss(0.0, 6.0) for v in base])

    failures = 0
    for k, q_deg in enumerate(configs):
        q = [math.radians(v) for v in q_deg]
        problems, fig = rrcheck.check_config(scene, q, 1e-6, 1e-6, 0.0)
        theirs_valid = not problems
        ours = rrsim_check(args.rrsim, args.scene, q_deg)
        notes = []
        if ours["valid"] != theirs_valid:
            notes.append("verdict differs: rrsim %s (%s), rrcheck %s (%s)" %
                         (ours["valid"], "; ".join(ours["problems"]), theirs_valid, "; ".join(problems)))
        their_clearance = fig["clearance"]
        our_clearance = ours["min_clearance"]
        # rrcheck floors a wall's distance at -radius inside the solid; compare where both are exact.
        if their_clearance >= 0.0 and their_clearance < 0.06 and abs(our_clearance - their_clearance) > 1e-6:
            notes.append("clearance differs: rrsim %.9f, rrcheck %.9f" % (our_clearance, their_clearance))
        if abs(ours["self_clearance"] - fig["self_clearance"]) > 1e-9:
            notes.append("self-clearance differs: rrsim %.9f, rrcheck %.9f" % (ours["self_clearance"], fig["self_clearance"]))
        if abs(ours["position_error"] - fig["pos_err"]) > 1e-9:
            notes.append("position error differs: rrsim %.3g, rrcheck %.3g" % (ours["position_error"], fig["pos_err"]))
        if k == 0 and args.expect_valid and not ours["valid"]:
            notes.append("expected the configuration to be valid: %s" % "; ".join(ours["problems"]))
        status = "ok" if not notes else "MISMATCH"
        print("config %d: %s valid=%s clearance %.9f (rrcheck %.9f)" %
              (k, status, ours["valid"], our_clearance, their_clearance))
        for n in notes:
            print("  " + n)
        failures += bool(notes)
    print("%d passed, %d failed" % (len(configs) - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
