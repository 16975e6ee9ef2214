#!/usr/bin/env python3
"""The bad input catalogue (tests/bad_inputs/manifest.txt): every case ends with its exit status
and one line naming the file and the cause, never a crash, and leaves output files as they were."""
import argparse
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rrsim_run  # noqa: E402

SENTINEL = "an output file from an earlier run\n"


def read_manifest(path):
    cases = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            fields = [x.strip() for x in line.split("|")]
            if len(fields) != 3:
                sys.exit("%s:%d: expected ARGUMENTS | EXIT | MESSAGE" % (path, number))
            cases.append((number, fields[0], int(fields[1]), fields[2]))
    return cases


def run_case(rrsim, catalogue, samples, arguments, status, message):
    work = tempfile.mkdtemp(prefix="rrsim_bad_")
    try:
        outs, news, argv, inputs = [], [], [], []
        for token in arguments.split():
            if token.startswith("{out}"):
                # "{out}.json": that file; "{out}/x.json": x.json in a folder that is a file.
                suffix = token[len("{out}"):]
                inside = suffix.startswith("/")
                path = os.path.join(work, "out%d%s" % (len(outs), "" if inside else suffix))
                with open(path, "w") as f:
                    f.write(SENTINEL)
                outs.append(path)
                token = path + suffix if inside else path
            elif token.startswith("{new}"):
                token = os.path.join(work, "new%d%s" % (len(news), token[len("{new}"):]))
                news.append(token)
            elif token.startswith("{samples}"):
                token = os.path.join(samples, token[len("{samples}/"):])
                inputs.append(token)
            elif re.match(r"^[\w/-]+\.[A-Za-z]+$", token):  # a file of the catalogue, existing or not
                token = os.path.join(catalogue, token)
                inputs.append(token)
            argv.append(token)
        result = rrsim_run.run(rrsim, argv)
        problems = rrsim_run.error_problems(result, status)
        lines = [l for l in result.stderr.splitlines() if l.strip() and not l.startswith("rrsim plan: ")]
        error = lines[-1] if lines else ""
        if message not in error:
            problems.append("the message lacks '%s'" % message)
        named = rrsim_run.named_file(error)
        if named is None or os.path.basename(named) not in tuple(os.path.basename(t) for t in inputs) + tuple(
                os.path.basename(t) for t in re.split(r"[\s:]+", message)):
            problems.append("the message names no file at fault (%s)" % named)
        for path in outs:
            with open(path) as f:
                if f.read() != SENTINEL:
                    problems.append("%s was changed" % os.path.basename(path))
        for path in news:
            if os.path.exists(path):
                problems.append("%s was written" % os.path.basename(path))
        left = sorted(set(os.listdir(work)) - {os.path.basename(p) for p in outs})
        if left:
            problems.append("files left behind: %s" % ", ".join(left))
        return problems, error
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rrsim", required=True)
    ap.add_argument("--catalogue", required=True, help="tests/bad_inputs")
    ap.add_argument("--samples", required=True)
    args = ap.parse_args()
    manifest = os.path.join(args.catalogue, "manifest.txt")
    cases = read_manifest(manifest)
    failed, used = 0, set()
    for number, arguments, status, message in cases:
        used.update(t for t in arguments.split() if os.path.exists(os.path.join(args.catalogue, t)))
        problems, error = run_case(args.rrsim, args.catalogue, args.samples, arguments, status, message)
        print("%s rrsim %s -> %s" % ("FAIL" if problems else "ok  ", arguments, error))
        for p in problems:
            print("     " + p)
        failed += bool(problems)
    # Every broken file of the catalogue is used by some case.
    for name in sorted(os.listdir(args.catalogue)):
        if name.endswith(".yaml") and name not in used:
            print("FAIL %s is in the catalogue but in no case of manifest.txt" % name)
            failed += 1
    print("%d cases run, %d failed" % (len(cases), failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
