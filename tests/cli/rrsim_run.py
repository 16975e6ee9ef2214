"""Helpers shared by the command tests: run rrsim, and judge an error the way spec section 5 asks."""
import os
import re
import subprocess

# What a crash or a sanitizer report leaves on stderr.
CRASH_MARKS = ("Traceback", "terminate called", "Segmentation fault", "Sanitizer", "runtime error:", "Aborted")


def run(rrsim, argv, timeout=300, env=None):
    """Runs rrsim with argv (and `env` added to the environment); returns the CompletedProcess
    (text, stdout and stderr captured)."""
    environment = dict(os.environ, **env) if env else None
    return subprocess.run([rrsim] + list(argv), capture_output=True, text=True, errors="replace", timeout=timeout,
                          env=environment)


def error_problems(result, status):
    """What is wrong with a failing run that should have ended with `status` and a one-line error:
    a list of short texts, empty when the exit status, the single 'rrsim: ' line and the absence
    of any crash are as they should be."""
    problems = []
    if result.returncode != status:
        problems.append("exit %d, expected %d" % (result.returncode, status))
    lines = [l for l in result.stderr.splitlines() if l.strip()]
    # `plan` reports progress on stderr as "rrsim plan: ..." about once a second; the error is the last line.
    errors = [l for l in lines if not l.startswith("rrsim plan: ")]
    if len(errors) != 1:
        problems.append("%d error lines on stderr, expected 1" % len(errors))
    elif not errors[0].startswith("rrsim: "):
        problems.append("the error does not start with 'rrsim: '")
    if any(mark in result.stderr + result.stdout for mark in CRASH_MARKS):
        problems.append("crash output")
    return problems


def named_file(error_line):
    """The file an error line names first ('rrsim: FILE[:LINE]: ...'), or None."""
    m = re.match(r"rrsim: (\S+?)(?::\d+)?: ", error_line)
    return m.group(1) if m else None
