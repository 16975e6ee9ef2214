#!/usr/bin/python3
"""Feeds every file of a folder (Debian's assimp-testmodels) to rrsim_mesh_probe (with --model,
also modeling every object), in parallel, each with a time limit. Fails on a crash (signal), a hang, an exit status other than 0
(imported) or 2 (refused), or a refusal that is not one line. Prints the counts."""

import argparse
import concurrent.futures
import os
import subprocess
import sys

# Files that are not models by their extension (textures, material libraries, notes, buffers);
# everything else is fed, and a file assimp cannot read must be refused cleanly.
SKIP = {".png", ".jpg", ".jpeg", ".bmp", ".tga", ".dds", ".gif", ".tif", ".tiff", ".psd", ".ktx",
        ".txt", ".md", ".mtl", ".bin", ".glsl", ".vert", ".frag", ".shader", ".xml", ".skeleton",
        ".material", ".json", ".py", ".sh", ".license", ".html", ".pdf", ".ini", ".cfg", ".pk3",
        ".wav", ".mp3", ".ogg", ".csv", ".log", ".zip", ".exe", ".lib"}


def probe(probe_exe, path, timeout, model):
    try:
        run = subprocess.run([probe_exe] + (["--model"] if model else []) + [path], capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return path, "hang", f"no answer within {timeout} s"
    err = run.stderr.decode("utf-8", "replace").strip()
    if run.returncode < 0:
        return path, "crash", f"signal {-run.returncode}"
    if run.returncode == 0:
        return path, "imported", run.stdout.decode("utf-8", "replace").strip().splitlines()[-1]
    if run.returncode == 2:
        # The refusal is the last line; a third-party parser may have printed before it
        # (OpenDDL writes "nullptr returned by creating DDLNode." on its own), which is noted.
        lines = err.split("\n")
        if not lines or not lines[-1].startswith(path + ": "):
            return path, "bad-message", repr(err)
        note = f" (preceded by library output: {lines[:-1]!r})" if len(lines) > 1 else ""
        return path, "refused", lines[-1] + note
    return path, "bad-exit", f"exit {run.returncode}: {err}"


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--probe", required=True)
    parser.add_argument("--models", default="/usr/share/assimp/models")
    parser.add_argument("--timeout", type=float, default=10.0)
    parser.add_argument("--jobs", type=int, default=max(2, os.cpu_count() or 2))
    parser.add_argument("--all-files", action="store_true", help="feed the skipped non-model files too")
    parser.add_argument("--model", action="store_true", help="model every imported object too (model_mesh)")
    parser.add_argument("--verbose", action="store_true")
    args = parser.parse_args()

    if not os.path.isdir(args.models):
        print(f"mesh_testmodels: {args.models} missing (install assimp-testmodels)")
        return 1
    files = []
    for root, _, names in os.walk(args.models):
        for name in sorted(names):
            if args.all_files or os.path.splitext(name)[1].lower() not in SKIP:
                files.append(os.path.join(root, name))
    files.sort()

    counts = {}
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for path, outcome, detail in pool.map(lambda f: probe(args.probe, f, args.timeout, args.model), files):
            counts[outcome] = counts.get(outcome, 0) + 1
            if outcome not in ("imported", "refused"):
                failures.append(f"{outcome}: {path}: {detail}")
            if args.verbose:
                print(f"{outcome}: {os.path.relpath(path, args.models)}: {detail}")

    for line in failures:
        print(line)
    summary = ", ".join(f"{k} {counts.get(k, 0)}" for k in ("imported", "refused", "crash", "hang", "bad-exit", "bad-message"))
    print(f"mesh_testmodels: {len(files)} files: {summary}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
