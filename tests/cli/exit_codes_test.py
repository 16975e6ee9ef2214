#!/usr/bin/env python3
"""Exit status and messages of `rrsim` for good and bad invocations (spec section 5)."""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--samples", required=True)
    ap.add_argument("--slow", action="store_true",
                    help="run the slow cases alone (a failing plan: seconds in Release, minutes under the sanitizers)")
    args = ap.parse_args()
    paper14 = os.path.join(args.samples, "paper14.yaml")
    six = os.path.join(args.samples, "six.yaml")
    tmp = tempfile.mkdtemp()
    broken = os.path.join(tmp, "broken.yaml")
    with open(broken, "w") as f:
        f.write("format: rrsim-scene/1\nrobot:\n  joints: R P Q\n  links: [1, 1, 1, 1]\n  radius: 0.02\n")

    ref = "0,0,90,25,0,-25,0,18,0,-18,30,0,-40,15"
    bent = "0,0,90,25,0,-25,0,18,0,-18,30,0,-40,25"
    # (arguments, expected status, substring expected on stdout or stderr)
    cases = [
        (["--help"], 0, "check"),
        (["check", "--help"], 0, "--q"),
        ([], 2, ""),
        (["frobnicate"], 2, ""),
        (["check"], 2, "scene"),
        (["check", paper14], 0, "start: collision-free"),
        (["check", paper14, "--q", ref], 0, "verdict: valid"),
        (["check", paper14, "--q", bent], 1, "orientation error"),
        (["check", paper14, "--q", "1,2,3"], 2, "expected 14 joint angles"),
        (["check", paper14, "--q", ref.replace("90", "ninety")], 2, "ninety"),
        (["check", os.path.join(tmp, "missing.yaml")], 2, "missing.yaml"),
        (["check", broken], 2, "robot.joints"),
        (["check", paper14, "--json"], 0, "\"joints\": 14"),
        (["export", paper14, "--urdf", os.path.join(tmp, "paper14.urdf")], 0, "14 revolute joints"),
        (["export", paper14, "--urdf", os.path.join(broken, "x.urdf")], 2, "x.urdf"),  # a file is no folder
        (["export", paper14], 2, "--urdf"),
        (["plan", paper14, "--timeout", "0.001"], 1, "time budget of 0.001 s exhausted while "),  # solving or planning
        (["plan", paper14, "--sample-period", "0"], 2, "--sample-period"),
        (["plan", paper14, "--sample-period", "5"], 2, "--sample-period"),
        (["plan", paper14, "--blend-clearance", "1.5"], 2, "--blend-clearance"),
        (["plan", paper14, "--blend-clearance", "much"], 2, "--blend-clearance"),
        (["plan", paper14, "--shorten", "--no-shorten"], 2, "--shorten excludes --no-shorten"),
    ]
    stuck_dir = os.path.join(tmp, "stuck")
    six_json = os.path.join(tmp, "six.json")

    def stuck_drawn_and_no_path_written(out):
        # The message describes the goal and the attempt the pull-back came back furthest from.
        for needle in ("the one the pull-back came back furthest from", "attempts on this goal: "):
            if needle not in out:
                return "the message does not say " + repr(needle)
        # Seconds of retries: the progress lines (one a second) name the goal and the retry.
        if not re.search(r"^rrsim plan: goal \d+[^\n]*: retry \d+ of 13: ", out, re.M):
            return "no progress line names a goal and a retry"
        for name in ("stuck.png", "stuck_sheet.png"):
            png = os.path.join(stuck_dir, name)
            if not os.path.isfile(png):
                return "no " + png
            with open(png, "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n":
                    return png + " is not a PNG"
        videos = [name for name in os.listdir(stuck_dir) if name in ("stuck.mp4", "stuck.avi")]
        if len(videos) != 1 or os.path.getsize(os.path.join(stuck_dir, videos[0])) == 0:
            return "no one video of the way back in " + stuck_dir + ": " + ", ".join(sorted(os.listdir(stuck_dir)))
        return "a path file was written: " + six_json if os.path.exists(six_json) else ""

    slow_cases = [
        # No path on six; the feed check says its first wall is not what blocks it; --render draws
        # where the pull-back stopped, and --json writes nothing.
        (["plan", six, "--feed-check", "--render", stuck_dir, "--json", six_json], 1,
         "feed check: thin_hole (threaded by L4 at the goal, 0.448 m from J1): on "
         "a 2-degree lattice of J1..J5 the crossing reaches J6 (0.65 m): those joints can feed it",
         stuck_drawn_and_no_path_written),
    ]
    if args.slow:
        cases = slow_cases
    failed = 0
    for argv, status, needle, *after in cases:
        run = subprocess.run([args.rrsim] + argv, capture_output=True, text=True)
        out = run.stdout + run.stderr
        ok = run.returncode == status and needle in out
        problem = after[0](out) if after else ""
        if problem:
            print("   " + problem)
            ok = False
        if status == 2 and argv and argv[0] != "--help":
            ok = ok and len(run.stderr.strip().splitlines()) >= 1 and "Traceback" not in out
        if status == 2 and argv[:1] == ["check"] and len(argv) > 1:
            ok = ok and len(run.stderr.strip().splitlines()) == 1  # one-line error
        print("%s rrsim %s -> %d (expected %d)" % ("ok  " if ok else "FAIL", " ".join(argv)[:80], run.returncode, status))
        if not ok:
            print("   stdout: %s\n   stderr: %s" % (run.stdout.strip()[:300], run.stderr.strip()[:300]))
            failed += 1
    print("%d passed, %d failed" % (len(cases) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
