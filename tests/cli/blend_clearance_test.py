"""`rrsim plan --blend-clearance`: the share of the planned path's clearance the blends keep.

On generated seed 142 (data/generated_142.yaml) a blend at full speed cuts the corner where the
tool comes out of wall1 close to its rim. With the default share (0.8) the blends keep 80% of what
the planned path keeps above the margin (up to 80% of the free clearance, 2 mm): that corner is
passed slower. With 0 they keep the margin alone: no corner is slowed, the trajectory is shorter
in time, and it comes closer to the obstacles.
"""
import argparse
import json
import os
import sys
import tempfile

from rrsim_run import run


def plan(rrsim, scene, folder, name, options):
    out = os.path.join(folder, name + ".json")
    result = run(rrsim, ["plan", scene, "--json", out] + options)
    if result.returncode != 0:
        sys.exit("rrsim plan %s failed (exit %d): %s" % (" ".join(options), result.returncode, result.stderr[-500:]))
    with open(out) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rrsim", required=True)
    parser.add_argument("--scene", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        planned = plan(args.rrsim, args.scene, folder, "planned", ["--stop-at-waypoints"])
        default = plan(args.rrsim, args.scene, folder, "default", [])
        margin_only = plan(args.rrsim, args.scene, folder, "margin_only", ["--blend-clearance", "0"])
    problems = []
    floor = 0.8 * min(planned["min_clearance"], 0.002)  # the scene's margin is 0
    if default["min_clearance"] < floor:
        problems.append("default: min clearance %.6f m under 80%% of the planned path's (%.6f m)"
                        % (default["min_clearance"], floor))
    if default["stats"]["slowed_corners"] < 1:
        problems.append("default: no corner slowed")
    if margin_only["stats"]["slowed_corners"] != 0 or margin_only["stats"]["stops"] != 0:
        problems.append("--blend-clearance 0: corners slowed or stopped at")
    if not margin_only["min_clearance"] < default["min_clearance"]:
        problems.append("--blend-clearance 0 keeps as much clearance as the default (%.6f m)" % margin_only["min_clearance"])
    if not margin_only["stats"]["duration"] < default["stats"]["duration"]:
        problems.append("--blend-clearance 0 takes no less time than the default")
    for p in problems:
        print("FAIL:", p)
    print("planned %.6f m; default %.6f m, %d slowed, %.2f s; --blend-clearance 0: %.6f m, %.2f s"
          % (planned["min_clearance"], default["min_clearance"], default["stats"]["slowed_corners"],
             default["stats"]["duration"], margin_only["min_clearance"], margin_only["stats"]["duration"]))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
