#!/usr/bin/env python3
"""The same input and options give byte-identical output files: every sample through solve
(default and --all), plan (--json and --csv) and export --urdf, and every mesh given through
model (--out and the --json report), run twice, the second time with the thread pools of the
libraries rrsim links (OpenMP, TBB) held to one thread. rrsim itself starts no threads. The only
bytes allowed to differ are the documented timing fields, stats.solve_us, stats.plan_us and stats.blend_us of
the solutions and path files and "seconds" of the model report (wall time by nature), which are
masked before comparing."""
import argparse
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rrsim_run  # noqa: E402

TIMING = re.compile(rb'("(?:solve_us|plan_us|blend_us|seconds)": )[-0-9.eE+]+')
SINGLE_THREAD = {"OMP_NUM_THREADS": "1", "OPENCV_FOR_THREADS_NUM": "1", "TBB_NUM_THREADS": "1"}


def outputs(rrsim, scene, folder, env):
    """Runs every command on the scene (or mesh) into `folder`; returns {file: bytes} and the exit statuses."""
    os.makedirs(folder)
    p = lambda name: os.path.join(folder, name)  # noqa: E731
    if scene.endswith(".yaml"):
        commands = [
            ["solve", scene, "--json", p("solve.json")],
            ["solve", scene, "--all", "--json", p("solve_all.json")],
            ["plan", scene, "--json", p("plan.json"), "--csv", p("plan.csv")],
            ["export", scene, "--urdf", p("robot.urdf")],
        ]
    else:
        commands = [["model", scene, "--out", p("model.yaml")], ["model", scene, "--json"]]
    statuses = []
    for argv in commands:
        result = rrsim_run.run(rrsim, argv, env=env)
        statuses.append(result.returncode)
        if argv[-1] == "--json":  # the report goes to standard output
            with open(p("model_report.json"), "w") as f:
                f.write(result.stdout)
    files = {}
    for name in sorted(os.listdir(folder)):
        with open(p(name), "rb") as f:
            files[name] = TIMING.sub(rb"\g<1>0", f.read())
    return files, statuses


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--samples", required=True)
    ap.add_argument("--meshes", nargs="*", default=[], help="mesh files for `rrsim model`")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="rrsim_determinism_")
    failed = 0
    inputs = [os.path.join(args.samples, f) for f in sorted(os.listdir(args.samples)) if f.endswith(".yaml")]
    for scene in inputs + args.meshes:
        stem = os.path.basename(scene)
        first, s1 = outputs(args.rrsim, scene, os.path.join(work, stem, "1"), None)
        second, s2 = outputs(args.rrsim, scene, os.path.join(work, stem, "2"), SINGLE_THREAD)
        problems = []
        if s1 != s2:
            problems.append("exit statuses differ: %s and %s" % (s1, s2))
        if sorted(first) != sorted(second):
            problems.append("different files written: %s and %s" % (sorted(first), sorted(second)))
        if not any(name.endswith((".json", ".yaml")) and name != "model_report.json" for name in first):
            problems.append("no output file written at all")
        for name in sorted(set(first) & set(second)):
            if first[name] != second[name]:
                problems.append("%s differs" % name)
        print("%s %s: %s (exit %s)" % ("FAIL" if problems else "ok  ", stem, ", ".join(
            "%s %d bytes" % (n, len(first[n])) for n in sorted(first)), s1))
        for problem in problems:
            print("     " + problem)
        failed += bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
